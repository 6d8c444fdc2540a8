import { withLinkCompare, writeCompare } from './compare/link';
import { validateDesign } from './design';
import { defaultDesign } from './defaults';
import { MAX_COORDINATE, MAX_POINTS } from './limits';
import { formatNumber, parseNumberText } from './numberText';
import { FAMILY_KEYS as PARAMS, schemeParameters } from './params';
import type { Result } from './result';
import type { Design, Point, Scheme } from './types';

/*
 * The share link: a readable, hand-editable URL fragment such as
 *
 *   #family=pitolli&h=0.5&N=2&M=3&closed=1&ends=free&level=auto&pts=0,0;1,0;0.5,0.6667;1,1;0,1
 *
 * family is bspline (N, M), pitolli (h, N, M) or gpp (m, h, and l for the k = 4 family).
 * closed is 1 or 0 (default 1), ends free or interpolate (default free), level auto or 0 … 12 (default auto),
 * pts the control points as x,y pairs separated by ';' (default the paper's polygon Π_c), and compare the second
 * scheme of side by side (compare=family:bspline,N:3,M:2; compare/link.ts), whose faults leave the rest to open.
 * Numbers are written in their shortest round-trip form, so that parseHash(formatHash(d)) is exactly d.
 * Two optional keys belong to the lessons, not the design: fig=<id> (a figure of the papers, e.g. pitolli-4 or
 * pitolli-6/right) and sweep=h1,h2,… (the h values overlaid); parseLink reads them, parseHash ignores them.
 */

/** Longest link parseHash reads: a full 5000-point design fits, anything longer is refused unread. */
export const MAX_HASH_LENGTH = 200_000;

const COMMON = ['family', 'compare', 'closed', 'ends', 'level', 'pts', 'fig', 'sweep'];

/** Most h values a sweep link may list. */
export const MAX_SWEEP = 8;
const FIGURE_KEY = /^[a-z0-9-]{1,40}(\/[a-z0-9-]{1,40})?$/;

/** What a link holds besides the design: the figure shown and the h values swept (null: none). */
export interface LinkExtras {
  readonly figure: string | null;
  readonly sweep: readonly number[] | null;
}

/** A link read in full: the design and the lessons' keys (and what of it was not applied), or a specific message. */
export type LinkResult = Result<{ readonly design: Design; readonly warning?: string } & LinkExtras>;

/** A design read from a link, and what of the link was left out of it (a malformed compare key). */
export type HashResult = Result<{ readonly design: Design; readonly warning?: string }>;

const NO_EXTRAS: LinkExtras = { figure: null, sweep: null };

/** The share link of a design, '#' included, with the figure and sweep keys after the design's when given. */
export function formatHash(design: Design, extras: LinkExtras = NO_EXTRAS): string {
  const params = schemeParameters(design.scheme).map(([key, value]) => `${key}=${formatNumber(value)}`);
  const pts = design.points.map(([x, y]) => `${formatNumber(x)},${formatNumber(y)}`).join(';');
  const level = design.level === 'auto' ? 'auto' : formatNumber(design.level);
  const compare = design.compare === undefined ? '' : `&compare=${writeCompare(design.compare)}`;
  const fig = extras.figure === null ? '' : `&fig=${extras.figure}`;
  const sweep = extras.sweep === null ? '' : `&sweep=${extras.sweep.map(formatNumber).join(',')}`;
  return `#family=${design.scheme.family}&${params.join('&')}${compare}&closed=${design.closed ? 1 : 0}&ends=${design.ends}&level=${level}&pts=${pts}${fig}${sweep}`;
}

type Read<T> = Result<{ readonly value: T }>;

const quote = (text: string): string => `'${text.length > 24 ? `${text.slice(0, 24)}…` : text}'`;

function decode(text: string): string | null {
  try {
    return decodeURIComponent(text.replace(/\+/g, ' '));
  } catch {
    return null;
  }
}

/** Splits "a=1&b=2" into a Map, refusing malformed escapes and duplicate keys. */
function splitPairs(text: string): Read<Map<string, string>> {
  const pairs = new Map<string, string>();
  for (const part of text.split('&')) {
    if (part.trim() === '') continue;
    const eq = part.indexOf('=');
    if (eq < 0) return { ok: false, error: `${quote(part)} is not key=value (truncated link?)` };
    const key = decode(part.slice(0, eq));
    const value = decode(part.slice(eq + 1));
    if (key === null || value === null) return { ok: false, error: `malformed percent-encoding in ${quote(part)}` };
    const name = key.trim();
    if (pairs.has(name)) return { ok: false, error: `duplicate key '${name}'` };
    pairs.set(name, value.trim());
  }
  return { ok: true, value: pairs };
}

function readNumber(name: string, text: string | undefined): Read<number> {
  if (text === undefined) return { ok: false, error: `${name} is missing` };
  if (text === '') return { ok: false, error: `${name} is empty (truncated link?)` };
  const value = parseNumberText(text);
  if (value === undefined || !Number.isFinite(value)) return { ok: false, error: `${name} must be a finite number, got ${quote(text)}` };
  return { ok: true, value };
}

function readScheme(pairs: Map<string, string>): Read<Scheme> {
  const family = pairs.get('family');
  if (family === undefined) return { ok: false, error: 'family is missing (expected bspline, pitolli or gpp)' };
  if (family !== 'bspline' && family !== 'pitolli' && family !== 'gpp') {
    return { ok: false, error: `unknown family ${quote(family)} (expected bspline, pitolli or gpp)` };
  }
  const allowed: readonly string[] = PARAMS[family];
  for (const key of pairs.keys()) {
    if (!COMMON.includes(key) && !allowed.includes(key)) {
      return { ok: false, error: `unknown key ${quote(key)} for family ${family} (expected ${[...COMMON, ...allowed].join(', ')})` };
    }
  }
  const values = new Map<string, number>();
  for (const key of allowed) {
    if (family === 'gpp' && key === 'l' && !pairs.has('l')) continue;
    const read = readNumber(key, pairs.get(key));
    if (!read.ok) return read;
    values.set(key, read.value);
  }
  const get = (key: string): number => values.get(key)!;
  if (family === 'bspline') return { ok: true, value: { family, N: get('N'), M: get('M') } };
  if (family === 'pitolli') return { ok: true, value: { family, h: get('h'), N: get('N'), M: get('M') } };
  const l = values.get('l');
  return { ok: true, value: l === undefined ? { family, m: get('m'), h: get('h') } : { family, m: get('m'), h: get('h'), l } };
}

function readPoints(text: string | undefined): Read<Point[]> {
  if (text === undefined) return { ok: true, value: defaultDesign.points.map(([x, y]) => [x, y] as const) };
  const body = text.replace(/;\s*$/, '');
  if (body === '') return { ok: false, error: 'pts is empty (expected x,y;x,y;…)' };
  let count = 1;
  for (let i = body.indexOf(';'); i >= 0; i = body.indexOf(';', i + 1)) count++;
  if (count > MAX_POINTS) return { ok: false, error: `pts has ${count} points; at most ${MAX_POINTS}` };
  const points: Point[] = [];
  for (const [index, pair] of body.split(';').entries()) {
    const coordinates = pair.split(',');
    if (coordinates.length !== 2) {
      const n = pair.trim() === '' ? 0 : coordinates.length;
      return { ok: false, error: `pts: point ${index + 1} has ${n} coordinate${n === 1 ? '' : 's'}, expected x,y` };
    }
    const xy: number[] = [];
    for (const [axis, text] of [['x', coordinates[0]!], ['y', coordinates[1]!]] as const) {
      const read = readNumber(`pts: point ${index + 1}: ${axis}`, text.trim());
      if (!read.ok) return read;
      if (Math.abs(read.value) > MAX_COORDINATE) return { ok: false, error: `pts: point ${index + 1}: |${axis}| must be at most 1e6, got ${text.trim()}` };
      xy.push(read.value === 0 ? 0 : read.value);
    }
    points.push([xy[0]!, xy[1]!]);
  }
  return { ok: true, value: points };
}

function readChoice<T>(name: string, text: string | undefined, options: Record<string, T>, fallback: T): Read<T> {
  if (text === undefined) return { ok: true, value: fallback };
  const value = Object.hasOwn(options, text) ? options[text] : undefined;
  if (value === undefined) return { ok: false, error: `${name} must be ${Object.keys(options).join(' or ')}, got ${quote(text)}` };
  return { ok: true, value };
}

const LEVELS: Record<string, number | 'auto'> = Object.fromEntries([['auto', 'auto'], ...Array.from({ length: 13 }, (_, j) => [String(j), j])]);

function readFigure(text: string | undefined): Read<string | null> {
  if (text === undefined) return { ok: true, value: null };
  if (!FIGURE_KEY.test(text)) return { ok: false, error: `fig must be a figure id such as pitolli-4, got ${quote(text)}` };
  return { ok: true, value: text };
}

function readSweep(text: string | undefined): Read<number[] | null> {
  if (text === undefined) return { ok: true, value: null };
  const parts = text.split(',');
  if (parts.length > MAX_SWEEP) return { ok: false, error: `sweep lists ${parts.length} values; at most ${MAX_SWEEP}` };
  const values: number[] = [];
  for (const [index, part] of parts.entries()) {
    const read = readNumber(`sweep: value ${index + 1}`, part.trim());
    if (!read.ok) return read;
    values.push(read.value);
  }
  return { ok: true, value: values };
}

/** Reads a share link (with or without '#'): the design (and what of it was not applied), or a specific message. */
export function parseHash(hash: string): HashResult {
  const link = parseLink(hash);
  if (!link.ok) return link;
  return link.warning === undefined ? { ok: true, design: link.design } : { ok: true, design: link.design, warning: link.warning };
}

/** Reads a share link with its lessons' keys: the design, the figure and the sweep, or a specific message. */
export function parseLink(hash: string): LinkResult {
  if (hash.length > MAX_HASH_LENGTH) return { ok: false, error: `the link is ${hash.length} characters long; at most ${MAX_HASH_LENGTH}` };
  const text = hash.trim().replace(/^#/, '');
  if (text.trim() === '') return { ok: false, error: 'the link is empty' };
  const pairs = splitPairs(text);
  if (!pairs.ok) return pairs;
  const scheme = readScheme(pairs.value);
  if (!scheme.ok) return scheme;
  const closed = readChoice('closed', pairs.value.get('closed'), { 0: false, 1: true }, true);
  if (!closed.ok) return closed;
  const ends = readChoice('ends', pairs.value.get('ends'), { free: 'free', interpolate: 'interpolate' } as const, 'free');
  if (!ends.ok) return ends;
  const levelText = pairs.value.get('level');
  if (levelText !== undefined && !Object.hasOwn(LEVELS, levelText)) {
    return { ok: false, error: `level must be auto or a whole number from 0 to 12, got ${quote(levelText)}` };
  }
  const points = readPoints(pairs.value.get('pts'));
  if (!points.ok) return points;
  const figure = readFigure(pairs.value.get('fig'));
  if (!figure.ok) return figure;
  const sweep = readSweep(pairs.value.get('sweep'));
  if (!sweep.ok) return sweep;
  const level = levelText === undefined ? 'auto' : LEVELS[levelText]!;
  const design = validateDesign({ scheme: scheme.value, points: points.value, closed: closed.value, ends: ends.value, level });
  if (!design.ok) return design;
  // A compare key that cannot be read costs only the second editor: the design opens, and the user is told why.
  const compared = withLinkCompare(design.design, pairs.value.get('compare'));
  return { ok: true, ...compared, figure: figure.value, sweep: sweep.value };
}
