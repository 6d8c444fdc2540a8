import { curvePoints } from './curve';
import type { Mask, Points } from './types';

/**
 * Exact points at x = i/M^level of the open curve Σ P_i b_i over [0, n−L+1], with b the blending
 * B-basis (§3): subdivision of Q = Cᵀ P. The curve starts at P_0 and ends at P_(n−1).
 */
export function openCurveEPI(points: Points, mask: Mask, level: number): Float64Array {
  return curvePoints(points, mask, level, { closed: false, ends: 'interpolate' });
}
