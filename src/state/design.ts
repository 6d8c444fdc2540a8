import * as v from 'valibot';
import { minimumPoints } from '../core/index';
import { familyOf, makeMask } from '../schemes/index';
import { MAX_POINTS } from '../core/budgets';
import { issueText, PARSE_CONFIG } from './messages';
import { schemeError } from './params';
import type { DesignResult } from './result';
import { designSchema } from './schemas';
import type { Design, Scheme } from './types';
import { t } from '../i18n/catalog';

/** The scheme with only its family's keys, each copied (lists too). */
function cleanScheme(scheme: Scheme): Scheme {
  const source = scheme as unknown as Record<string, unknown>;
  const clean: Record<string, unknown> = { family: scheme.family };
  for (const field of familyOf(scheme).fields) {
    const value = source[field.name];
    if (value === undefined) continue;
    clean[field.name] = Array.isArray(value) ? [...value] : value;
  }
  return clean as unknown as Scheme;
}

/**
 * Why a curve of `count` control points cannot be drawn with a valid scheme, open or closed, or null: a closed
 * curve needs 2 points, an open one a whole span of the mask (its support length L), and none more than MAX_POINTS.
 */
export function pointCountError(scheme: Scheme, count: number, closed: boolean): string | null {
  if (count > MAX_POINTS) return t('design.tooManyPoints', { max: String(MAX_POINTS), count: String(count) });
  const needed = minimumPoints(makeMask(scheme), closed);
  if (count >= needed) return null;
  return t(closed ? 'design.closedNeeds' : 'design.openNeeds', { needed: String(needed), max: String(MAX_POINTS), count: String(count) });
}

/** What a door calls the design's fields in its messages: a link says pts, a file controlPoints. */
export interface FieldNames {
  readonly points: string;
}

const DESIGN_FIELDS: FieldNames = { points: 'points' };

/**
 * A fresh, well-formed copy of the value if it is a usable design: finite points of size ≤ 1e6, as many as the
 * scheme and closure need and at most 5000, a level 'auto' or 0 … 12, and a scheme whose mask can be made with
 * every parameter in its range. Every door (link, file, autosave, saved design, loadDesign) goes through here.
 */
export function validateDesign(value: unknown, names: FieldNames = DESIGN_FIELDS): DesignResult {
  const parsed = v.safeParse(designSchema, value, PARSE_CONFIG);
  if (!parsed.success) return { ok: false, error: issueText(parsed.issues) };
  const { output } = parsed;
  const scheme = cleanScheme(output.scheme);
  const error = schemeError(scheme);
  if (error !== null) return { ok: false, error: t('design.scheme', { error }) };
  const countError = pointCountError(scheme, output.points.length, output.closed);
  if (countError !== null) return { ok: false, error: t('design.field', { field: names.points, error: countError }) };
  const points = output.points.map(([x, y]) => [x, y] as const);
  const design: Design = { scheme, points, closed: output.closed, ends: output.ends, level: output.level };
  if (output.compare === undefined) return { ok: true, design };
  const compare = cleanScheme(output.compare);
  const compareError = schemeError(compare) ?? pointCountError(compare, points.length, output.closed);
  if (compareError !== null) return { ok: false, error: t('design.compare', { error: compareError }) };
  return { ok: true, design: { ...design, compare } };
}

export function schemesEqual(a: Scheme, b: Scheme): boolean {
  if (a.family !== b.family) return false;
  const x = a as unknown as Record<string, unknown>;
  const y = b as unknown as Record<string, unknown>;
  return familyOf(a).fields.every((field) => {
    const u = x[field.name];
    const v = y[field.name];
    if (Array.isArray(u) && Array.isArray(v)) return u.length === v.length && u.every((value, k) => value === v[k]);
    return u === v;
  });
}

/** Whether two designs describe the same curve settings (numbers compared with ===, so 0 equals −0). */
export function designsEqual(a: Design, b: Design): boolean {
  if (a === b) return true;
  if (!schemesEqual(a.scheme, b.scheme) || a.closed !== b.closed || a.ends !== b.ends || a.level !== b.level) return false;
  if (a.compare === undefined || b.compare === undefined ? a.compare !== b.compare : !schemesEqual(a.compare, b.compare)) return false;
  if (a.points.length !== b.points.length) return false;
  return a.points.every((p, i) => {
    const q = b.points[i]!;
    return p[0] === q[0] && p[1] === q[1];
  });
}
