import { t } from '../../i18n/catalog';
import { writeCompare } from '../compare/link';
import { designsEqual } from '../design';
import { closeFigureActions } from '../figures/actions';
import { figureKey } from '../link/figureKey';
import { parseLink } from '../link/link';
import { FAMILY_KEYS, readFamily, SCHEME_KEYS } from '../link/schemeKeys';
import { quoted } from '../messages';
import { formatNumber } from '../numberText';
import { schemeForChoice } from '../params';
import type { Result } from '../result';
import type { Action, AppState, Design, Family } from '../types';

/*
 * A partial design from a host page (a ripplet:set message, a <ripplet-editor>'s attributes): the link's design
 * keys by the names a host writes (scheme for family, points for pts), plus figure. It is written into a link and
 * read by the link's own parser, so that a host is held to exactly the rules and messages of a link.
 */

const OTHER_KEYS = ['scheme', 'family', 'points', 'closed', 'ends', 'level', 'figure'] as const;
export const PATCH_KEYS: readonly string[] = [...OTHER_KEYS, ...SCHEME_KEYS];

/** What a patch does: the design it gives, and the figure it opens (a key), closes (null) or leaves (undefined). */
export type PatchResult = Result<{ readonly design: Design; readonly figure: string | null | undefined }>;

const isRecord = (value: unknown): value is Record<string, unknown> => typeof value === 'object' && value !== null && !Array.isArray(value);

/** A value as link text: numbers in their shortest exact form, strings as they are; null for anything else. */
function text(value: unknown): string | null {
  if (typeof value === 'number') return Number.isFinite(value) ? formatNumber(value) : null;
  if (typeof value === 'string') return value.trim();
  return null;
}

/** points as [[x, y], …] or as the link writes them ("x,y;x,y;…"). */
function pointsText(value: unknown): Result<{ readonly text: string }> {
  if (typeof value === 'string') return { ok: true, text: value };
  if (!Array.isArray(value)) return { ok: false, error: t('embedApi.pointsShape') };
  const pairs: string[] = [];
  for (const [index, point] of value.entries()) {
    const [x, y] = Array.isArray(point) && point.length === 2 ? point.map(text) : [null, null];
    if (typeof point?.[0] !== 'number' || typeof point?.[1] !== 'number' || x == null || y == null) {
      return { ok: false, error: t('embedApi.pointNumbers', { index: index + 1 }) };
    }
    pairs.push(`${x},${y}`);
  }
  return { ok: true, text: pairs.join(';') };
}

function closedText(value: unknown): string | null {
  if (value === true || value === 1 || value === '1' || value === 'true' || value === '') return '1';
  if (value === false || value === 0 || value === '0' || value === 'false') return '0';
  return null;
}

/** h, N, M, …, or one of them in lower case: an HTML attribute's name (n for N). */
const isParamName = (key: string): boolean => SCHEME_KEYS.includes(key) || SCHEME_KEYS.some((own) => own.toLowerCase() === key);
const ownParam = (keys: readonly string[], key: string): boolean => keys.includes(key) || keys.some((own) => own.toLowerCase() === key);

/** The key of `input` that names a family's parameter: its own name, or in lower case (an HTML attribute's n). */
function paramKey(input: Record<string, unknown>, key: string, keys: readonly string[]): string | undefined {
  if (Object.hasOwn(input, key)) return key;
  const lower = key.toLowerCase();
  return lower !== key && !keys.includes(lower) && Object.hasOwn(input, lower) ? lower : undefined;
}

/** The design a patch gives over `state`, and its figure; a message in the link's words when it is refused. */
export function readPatch(state: AppState, input: unknown): PatchResult {
  if (!isRecord(input)) return { ok: false, error: t('embedApi.designObject') };
  for (const key of Object.keys(input)) {
    if (!(OTHER_KEYS as readonly string[]).includes(key) && !isParamName(key)) {
      return { ok: false, error: t('embedApi.unknownKey', { key: quoted(key), keys: PATCH_KEYS.join(', ') }) };
    }
  }
  let figure: string | null | undefined;
  let base: Design = state.design;
  if (Object.hasOwn(input, 'figure')) {
    const value = input.figure;
    if (value === null || value === '') figure = null;
    else {
      const read = typeof value === 'string' ? figureKey.read(value) : { ok: false as const, error: t('embedApi.figureId') };
      if (!read.ok) return read;
      const designed = figureKey.design!(read.value);
      // The link's wording speaks of a family to open instead; a host's figure has none.
      if (!designed.ok) return { ok: false, error: t('refuse.figure.none', { figure: String(read.value) }) };
      figure = read.value;
      base = designed.design;
    }
  }

  const familyValue = input.scheme ?? input.family;
  let family: Family = base.scheme.family;
  if (familyValue !== undefined) {
    const read = readFamily(typeof familyValue === 'string' ? familyValue.trim() : String(familyValue));
    if (!read.ok) return { ok: false, error: read.error.replace('family', 'scheme') };
    family = read.value;
  }
  const { keys } = FAMILY_KEYS[family];
  for (const key of Object.keys(input)) {
    if (isParamName(key) && !ownParam(keys, key)) {
      return { ok: false, error: t('embedApi.notAParameter', { key, family, keys: keys.join(', ') }) };
    }
  }
  // The parameters not given keep their values, or take the new family's own when the family changes.
  const from = base.scheme.family === family ? base.scheme : schemeForChoice(base.scheme, family);
  const pairs = new Map<string, string>([['family', family], ...FAMILY_KEYS[family].write(from)]);
  for (const key of keys) {
    const given = paramKey(input, key, keys);
    if (given === undefined) continue;
    const value = input[given];
    const written = key === 'a' && Array.isArray(value) ? value.map(text).join(',') : text(value);
    if (written === null) return { ok: false, error: t('embedApi.number', { key, value: quoted(JSON.stringify(value) ?? String(value)) }) };
    pairs.set(key, written);
  }
  if (base.compare !== undefined) pairs.set('compare', writeCompare(base.compare));

  if (Object.hasOwn(input, 'closed')) {
    const closed = closedText(input.closed);
    if (closed === null) return { ok: false, error: t('embedApi.closed', { value: quoted(JSON.stringify(input.closed) ?? String(input.closed)) }) };
    pairs.set('closed', closed);
  } else pairs.set('closed', base.closed ? '1' : '0');
  for (const key of ['ends', 'level'] as const) {
    const value = Object.hasOwn(input, key) ? text(input[key]) : String(base[key]);
    if (value === null) return { ok: false, error: t('embedApi.textOrNumber', { key }) };
    pairs.set(key, value);
  }
  const points = Object.hasOwn(input, 'points') ? pointsText(input.points) : { ok: true as const, text: base.points.map(([x, y]) => `${formatNumber(x)},${formatNumber(y)}`).join(';') };
  if (!points.ok) return points;
  pairs.set('pts', points.text);

  const link = [...pairs].map(([key, value]) => `${key}=${encodeURIComponent(value)}`).join('&');
  const read = parseLink(link);
  if (!read.ok) return { ok: false, error: read.error.replace(/\bpts\b/g, 'points').replace(/\bfamily\b/g, 'scheme') };
  return { ok: true, design: read.design, figure };
}

/** The actions that apply a read patch: the design as one undoable loadDesign, then the figure's own actions. */
export function patchActions(state: AppState, patch: Extract<PatchResult, { ok: true }>): Action[] {
  const actions: Action[] = designsEqual(patch.design, state.design) ? [] : [{ type: 'design/load', design: patch.design }];
  if (patch.figure === null && state.teach.lessons.figure !== null) actions.push(...closeFigureActions());
  if (typeof patch.figure === 'string') {
    const opened = figureKey.open(patch.figure, { ...state, design: patch.design });
    actions.push(...opened.actions);
  }
  return actions;
}

