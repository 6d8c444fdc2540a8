import { integerValuesOf } from './integerValues';
import { supportLength } from './maskShape';
import type { CheckedMask, Points } from './types';
import { convolveRange } from './convolve';
import { subdivideToLevel } from './step';

/** The open curve γ(t) = Σ P_k φ(t − k) at t = L − 1 + i/M^level, i = 0 … (n − L + 1)·M^level: free ends (19). */
export function freeCurve(points: Points, mask: CheckedMask, level: number): Float64Array {
  const n = points.length / 2;
  const L = supportLength(mask);
  const grow = mask.dilation ** level;
  const fine = subdivideToLevel(points, mask, level, { dim: 2, closed: false });
  const first = (L - 1) * grow;
  return convolveRange(fine, integerValuesOf(mask), { dim: 2, closed: false, from: first, to: first + (n - L + 1) * grow });
}
