import { withLinkCompare, writeCompare } from '../compare/link';
import { defaultDesign } from '../defaults';
import { validateDesign } from '../design';
import { MAX_COORDINATE, MAX_HASH_LENGTH, MAX_POINTS } from '../../core/budgets';
import { quoted } from '../messages';
import { formatNumber } from '../numberText';
import type { Result } from '../result';
import type { AppState, Design, Point, Scheme } from '../types';
import { EXTRA_NAMES, extraKey, type LinkExtras } from './extras';
import { readChoice, readError, readNumber, readOk, splitPairs, type Read } from './read';
import { FAMILY_KEYS, readFamily, SCHEME_KEYS } from './schemeKeys';
import { t } from '../../i18n/catalog';

/*
 * The share link: a readable, hand-editable URL fragment such as
 *
 *   #family=pitolli&h=0.5&N=2&M=3&closed=1&ends=free&level=auto&pts=0,0;1,0;0.5,0.6667;1,1;0,1&fig=pitolli-4
 *
 * The design keys are family and its parameters (schemeKeys.ts), closed (1 or 0, default 1), ends (free or
 * interpolate, default free), level (auto or 0 … 12, default auto) and pts (x,y pairs separated by ';', default
 * the paper's polygon Π_c), and compare, the second scheme of side by side (compare=family:bspline,N:3,M:2;
 * compare/link.ts), whose faults cost only the second editor. The view-only keys after them are declared in
 * extras.ts. Numbers are written in their shortest round-trip form, so that reading a written link gives exactly the same design.
 * A link without family takes its design from an extra that names one (fig=pitolli-1), the keys it does
 * hold (pts, closed, …) on top.
 */

const DESIGN_KEYS = ['family', 'compare', 'closed', 'ends', 'level', 'pts'] as const;

/** A link read in full: its design and its view-only keys (and what of it was not applied), or a specific message. */
export type LinkResult = Result<{ readonly design: Design; readonly extras: LinkExtras; readonly warning?: string }>;

/** The link of a design, '#' included, with the view-only keys after the design's. */
export function formatLink(design: Design, extras: LinkExtras = {}): string {
  const scheme = FAMILY_KEYS[design.scheme.family].write(design.scheme).map(([key, text]) => `${key}=${text}`);
  const pts = design.points.map(([x, y]) => `${formatNumber(x)},${formatNumber(y)}`).join(';');
  const level = design.level === 'auto' ? 'auto' : formatNumber(design.level);
  const compare = design.compare === undefined ? '' : `&compare=${writeCompare(design.compare)}`;
  const designPart = `#family=${design.scheme.family}&${scheme.join('&')}${compare}&closed=${design.closed ? 1 : 0}&ends=${design.ends}&level=${level}&pts=${pts}`;
  const extra = EXTRA_NAMES.flatMap((name) => {
    const value = extras[name];
    return value === undefined ? [] : [`&${name}=${extraKey(name).write(value)}`];
  });
  return designPart + extra.join('');
}

/** The view-only keys the app state shows now. */
export function currentExtras(state: AppState): LinkExtras {
  const extras: Record<string, unknown> = {};
  for (const name of EXTRA_NAMES) {
    const value = extraKey(name).current(state);
    if (value !== undefined) extras[name] = value;
  }
  return extras as LinkExtras;
}

/** The link of everything the app shows: what the address bar and Copy link hold. */
export function stateLink(state: AppState): string {
  return formatLink(state.design, currentExtras(state));
}

function readPoints(text: string): Read<Point[]> {
  const body = text.replace(/;\s*$/, '');
  if (body === '') return readError(t('link.ptsEmpty'));
  let count = 1;
  for (let i = body.indexOf(';'); i >= 0; i = body.indexOf(';', i + 1)) count++;
  if (count > MAX_POINTS) return readError(t('link.ptsCount', { count: String(count), max: String(MAX_POINTS) }));
  const points: Point[] = [];
  for (const [index, pair] of body.split(';').entries()) {
    const coordinates = pair.split(',');
    if (coordinates.length !== 2) {
      const n = pair.trim() === '' ? 0 : coordinates.length;
      return readError(t('link.ptsCoordinates', { index: String(index + 1), count: n }));
    }
    const xy: number[] = [];
    for (const [axis, text] of [['x', coordinates[0]!], ['y', coordinates[1]!]] as const) {
      const read = readNumber(t('link.ptsPoint', { index: String(index + 1), axis }), text.trim());
      if (!read.ok) return read;
      if (Math.abs(read.value) > MAX_COORDINATE) return readError(t('link.ptsLarge', { index: String(index + 1), axis, text: text.trim() }));
      xy.push(read.value + 0);
    }
    points.push([xy[0]!, xy[1]!]);
  }
  return readOk(points);
}

const LEVELS: Record<string, number | 'auto'> = Object.fromEntries([['auto', 'auto'], ...Array.from({ length: 13 }, (_, j) => [String(j), j])]);

/** The scheme the link names, or the base design's when it names no family (then it may hold no parameter either). */
function readScheme(pairs: Map<string, string>, base: Design | null): Read<Scheme> {
  const familyText = pairs.get('family');
  if (familyText === undefined && base !== null) {
    const stray = SCHEME_KEYS.find((key) => pairs.has(key));
    if (stray !== undefined) return readError(t('link.withoutFamily', { key: stray, family: base.scheme.family }));
    return readOk(base.scheme);
  }
  const family = readFamily(familyText);
  if (!family.ok) return family;
  return FAMILY_KEYS[family.value].read((key) => pairs.get(key));
}

function unknownKey(pairs: Map<string, string>, family: Scheme['family'] | undefined): string | null {
  const allowed = [...DESIGN_KEYS, ...(family === undefined ? [] : FAMILY_KEYS[family].keys), ...EXTRA_NAMES];
  for (const key of pairs.keys()) {
    if (!allowed.includes(key)) {
      const expected = { key: quoted(key), allowed: allowed.join(', ') };
      return family === undefined ? t('link.unknownKey', expected) : t('link.unknownKeyFor', { ...expected, family });
    }
  }
  return null;
}

/** Reads a link (with or without '#'): the design and the view-only keys, or a specific message. */
export function parseLink(hash: string): LinkResult {
  if (hash.length > MAX_HASH_LENGTH) return { ok: false, error: t('link.tooLong', { length: String(hash.length), max: String(MAX_HASH_LENGTH) }) };
  const text = hash.trim().replace(/^#/, '');
  if (text.trim() === '') return { ok: false, error: t('link.blank') };
  const split = splitPairs(text);
  if (!split.ok) return split;
  const pairs = split.value;

  const extras: Record<string, unknown> = {};
  let base: Design | null = null;
  for (const name of EXTRA_NAMES) {
    const textValue = pairs.get(name);
    if (textValue === undefined) continue;
    const key = extraKey(name);
    const read = key.read(textValue);
    if (!read.ok) return read;
    extras[name] = read.value;
    if (base === null && key.design !== undefined && !pairs.has('family')) {
      const designed = key.design(read.value);
      if (!designed.ok) return designed;
      base = designed.design;
    }
  }

  const scheme = readScheme(pairs, base);
  if (!scheme.ok) return scheme;
  const unknown = unknownKey(pairs, pairs.has('family') ? scheme.value.family : undefined);
  if (unknown !== null) return { ok: false, error: unknown };
  const from = base ?? defaultDesign;
  const closed = readChoice('closed', pairs.get('closed'), { 0: false, 1: true }, from.closed);
  if (!closed.ok) return closed;
  const ends = readChoice('ends', pairs.get('ends'), { free: 'free', interpolate: 'interpolate' } as const, from.ends);
  if (!ends.ok) return ends;
  const levelText = pairs.get('level');
  if (levelText !== undefined && !Object.hasOwn(LEVELS, levelText)) {
    return { ok: false, error: t('link.level', { text: quoted(levelText) }) };
  }
  const ptsText = pairs.get('pts');
  const points = ptsText === undefined ? readOk(from.points.map(([x, y]) => [x, y] as const)) : readPoints(ptsText);
  if (!points.ok) return points;
  const level = levelText === undefined ? from.level : LEVELS[levelText]!;
  const design = validateDesign({ scheme: scheme.value, points: points.value, closed: closed.value, ends: ends.value, level }, { points: 'pts' });
  if (!design.ok) return design;
  // A compare key that cannot be read costs only the second editor: the design opens, and the user is told why.
  // Without one, a figure the link opens by itself brings its own (fig=pitolli-6: left beside right).
  const compareText = pairs.get('compare') ?? (pairs.has('family') || base?.compare === undefined ? undefined : writeCompare(base.compare));
  const compared = withLinkCompare(design.design, compareText);
  return { ok: true, ...compared, extras: extras as LinkExtras };
}
