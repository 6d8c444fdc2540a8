import { integerValues } from './integerValues';
import { checkInteger, checkOutputSize } from './internal/limits';
import { convolveRange } from './internal/convolve';
import { sequenceLength, subdivideToLevel } from './internal/step';
import { supportLength } from './support';
import type { CurveOptions, Mask, Points } from './types';

/** Fewest control points a curve needs: a closed polygon two, an open one L (one whole span). */
export function minimumPoints(mask: Mask, closed: boolean): number {
  return closed ? 2 : Math.max(2, supportLength(mask));
}

/** Checks the control points of a curve and returns their number n: finite x, y pairs, at least minimumPoints. */
export function checkPoints(points: Points, mask: Mask, closed: boolean): number {
  const n = points.length / 2;
  if (!Number.isInteger(n)) throw new RangeError(`points must hold x, y pairs (an even length), got length ${points.length}.`);
  const min = minimumPoints(mask, closed);
  if (n < min) {
    throw new RangeError(`points: ${closed ? 'a closed' : 'an open'} curve with this mask needs at least ${min} control points, got ${n}.`);
  }
  for (let i = 0; i < points.length; i++) {
    if (!Number.isFinite(points[i])) throw new RangeError(`points must be finite numbers; entry ${i} is ${points[i]}.`);
  }
  return n;
}

/**
 * Exact limit-curve points γ(i / M^level), γ(t) = Σ P_k φ(t − k) (19): subdivide `level` times,
 * then apply the limit stencil. A closed polygon of n points gives n·M^level points; an open one
 * gives the range t ∈ [L−1, n] where the basis sums to 1, (n−L+1)·M^level + 1 points.
 */
export function limitPoints(points: Points, mask: Mask, level: number, options: CurveOptions): Float64Array {
  checkInteger(level, 'level', 0);
  const { closed } = options;
  const n = checkPoints(points, mask, closed);
  const L = supportLength(mask);
  const grow = mask.dilation ** level;
  const count = closed ? n * grow : (n - L + 1) * grow + 1;
  checkOutputSize(2 * Math.max(count, sequenceLength(n, mask, level, closed)), `limitPoints at level ${level}`);
  const phi = integerValues(mask);
  const fine = subdivideToLevel(points, mask, level, { dim: 2, closed });
  const from = closed ? 0 : (L - 1) * grow;
  return convolveRange(fine, phi, { dim: 2, closed, from, to: from + count - 1 });
}
