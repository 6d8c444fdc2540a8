import { bBasisBlocks, transposeApply } from './bbasis';
import { checkInteger } from './internal/limits';
import { checkPoints, limitPoints } from './limitPoints';
import { supportLength } from './support';
import type { Mask, Points } from './types';

/**
 * Exact points at x = i/M^level of the open curve Σ P_i b_i over [0, n−L+1], with b the blending
 * B-basis (§3): subdivision of Q = Cᵀ P. The curve starts at P_0 and ends at P_(n−1).
 */
export function openCurveEPI(points: Points, mask: Mask, level: number): Float64Array {
  checkInteger(level, 'level', 0);
  const n = checkPoints(points, mask, false);
  const beta = n - supportLength(mask) + 1;
  // Σ P_i b_i = Σ_k (Cᵀ P)_k φ(x − k + L − 1), and limitPoints covers t ∈ [L−1, n], which is x ∈ [0, β].
  const transformed = transposeApply(bBasisBlocks(mask, 0, beta), points, 2);
  return limitPoints(transformed, mask, level, { closed: false });
}
