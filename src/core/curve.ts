import type { Ends } from './curveLayout';
import { checkInteger, checkOut, closedOption } from './internal/limits';
import { freeCurvePoints } from './limitCurve';
import { epiControlPolygon, openCurveEPI } from './openCurveEPI';
import { checkMask } from './support';
import type { Mask, Points } from './types';

export { checkPoints, curveLayout, minimumPoints } from './curveLayout';
export type { CurveLayout, Ends } from './curveLayout';
export { limitPoints } from './limitCurve';

/** How curvePoints draws: the curve's kind, and caller-owned memory to reuse. */
export interface CurvePointsOptions {
  readonly closed: boolean;
  /** Open curves only; 'free' when left out. */
  readonly ends?: Ends;
  /** Written into when it has the result's length, 2·count (it must not share memory with the points). */
  readonly out?: Float64Array | undefined;
  /** At least layout.scratch numbers, to subdivide in without allocating; its contents are overwritten. */
  readonly scratch?: Float64Array | undefined;
}

/**
 * The drawn points of a curve: exact points at the parameters domain[0] + i / M^level of its layout.
 * Closed and free curves are γ(t) = Σ P_k φ(t − k) (19): subdivide `level` times, then apply the limit
 * stencil. Interpolated ends subdivide Q = Cᵀ P instead, whose limit is Σ P_i b_i on the blending B-basis (§3),
 * from P_0 to P_(n−1). A RangeError names what is wrong, including a mask without a blending B-basis.
 */
export function curvePoints(points: Points, given: Mask, level: number, options: CurvePointsOptions): Float64Array {
  const mask = checkMask(given);
  const closed = closedOption(options);
  const { ends = 'free', out, scratch } = options;
  checkInteger(level, 'level', 0);
  if (ends !== 'free' && ends !== 'interpolate') throw new RangeError(`options.ends must be 'free' or 'interpolate', got ${String(ends)}.`);
  if (!closed && ends === 'interpolate') {
    const curve = openCurveEPI(points, mask, level);
    if (out === undefined) return curve;
    checkOut(out, curve.length, [points, scratch]);
    out.set(curve);
    return out;
  }
  return freeCurvePoints(points, mask, level, { closed, out, scratch });
}

/**
 * The polygon that plain subdivision refines for this curve: the points themselves, or for interpolated
 * open ends Q = Cᵀ P with C the blending B-basis matrix on [0, n − L + 1] (§3). Σ P_i b_i(x) =
 * Σ_k Q_k φ(x − k + L − 1), and t = x + L − 1 ∈ [L − 1, n] is the range the free curve covers.
 */
export function controlPolygon(points: Points, mask: Mask, options: Pick<CurvePointsOptions, 'closed' | 'ends'>): Points {
  if (options.closed || (options.ends ?? 'free') === 'free') return points;
  return epiControlPolygon(points, mask);
}
