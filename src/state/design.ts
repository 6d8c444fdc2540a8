import * as v from 'valibot';
import { makeMask, minimumPoints } from '../core/index';
import { schemeError } from './params';
import type { DesignResult } from './result';
import { designSchema, issueText } from './schemas';
import type { Design, Scheme } from './types';

function cleanScheme(scheme: Scheme): Scheme {
  switch (scheme.family) {
    case 'bspline':
      return { family: 'bspline', N: scheme.N, M: scheme.M };
    case 'pitolli':
      return { family: 'pitolli', h: scheme.h, N: scheme.N, M: scheme.M };
    case 'gpp':
      return scheme.l === undefined ? { family: 'gpp', m: scheme.m, h: scheme.h } : { family: 'gpp', m: scheme.m, h: scheme.h, l: scheme.l };
  }
}

/**
 * A fresh, well-formed copy of the value if it is a usable design: 1 … 5000 finite points of size ≤ 1e6,
 * a level 'auto' or 0 … 12, and a scheme (and a compare scheme, if any) that makeMask accepts with every
 * parameter in its range.
 */
export function validateDesign(value: unknown): DesignResult {
  const parsed = v.safeParse(designSchema, value, { abortEarly: true });
  if (!parsed.success) return { ok: false, error: issueText(parsed.issues) };
  const { output } = parsed;
  const scheme = cleanScheme(output.scheme);
  const error = schemeError(scheme);
  if (error !== null) return { ok: false, error: `scheme: ${error}` };
  const points = output.points.map(([x, y]) => [x, y] as const);
  const design: Design = { scheme, points, closed: output.closed, ends: output.ends, level: output.level };
  if (output.compare === undefined) return { ok: true, design };
  const compare = cleanScheme(output.compare);
  const compareError = schemeError(compare);
  if (compareError !== null) return { ok: false, error: `compare: ${compareError}` };
  return { ok: true, design: { ...design, compare } };
}

/** Whether a curve of `count` points can be drawn with the scheme, open or closed: null, or why not. */
export function pointCountError(scheme: Scheme, count: number, closed: boolean): string | null {
  const needed = minimumPoints(makeMask(scheme), closed);
  return count >= needed ? null : `a${closed ? ' closed' : 'n open'} curve with this scheme needs at least ${needed} control points, not ${count}`;
}

export function schemesEqual(a: Scheme, b: Scheme): boolean {
  switch (a.family) {
    case 'bspline':
      return b.family === 'bspline' && a.N === b.N && a.M === b.M;
    case 'pitolli':
      return b.family === 'pitolli' && a.h === b.h && a.N === b.N && a.M === b.M;
    case 'gpp':
      return b.family === 'gpp' && a.m === b.m && a.h === b.h && a.l === b.l;
  }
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
