import { integerValues } from './integerValues';
import { checkBoolean, checkFiniteOutput, checkInteger, checkOutputSize, checkPointArray, checkWork, closedOption } from './limits';
import { applyLimitStencil } from './refinable';
import { lengthAfter, subdivideTimes } from './subdivide';
import { checkMask, supportLength } from './support';
import type { CurveOptions, Mask, Points } from './types';

/** Fewest control points a curve needs: a closed polygon two, an open one L (one whole span). */
export function minimumPoints(mask: Mask, closed: boolean): number {
  checkMask(mask);
  checkBoolean(closed, 'closed');
  return closed ? 2 : Math.max(2, supportLength(mask));
}

/** Checks the control points of a curve and returns their number n: finite x, y pairs, at least minimumPoints. */
export function checkPoints(points: Points, mask: Mask, closed: boolean): number {
  const n = checkPointArray(points, 0);
  const min = minimumPoints(mask, closed);
  if (n < min) {
    throw new RangeError(`points: ${closed ? 'a closed' : 'an open'} curve with this mask needs at least ${min} control points, got ${n}.`);
  }
  return n;
}

/** Multiply-adds per output of all the steps together: ⌈(K+1)/M⌉ taps, over the geometric sum of the levels' lengths. */
export function stepTaps(mask: Mask): number {
  const M = mask.dilation;
  return (Math.ceil(mask.coefficients.length / M) * M) / (M - 1);
}

/**
 * Exact limit-curve points γ(i / M^level), γ(t) = Σ P_k φ(t − k) (19): subdivide `level` times,
 * then apply the limit stencil (`options` left out: an open polygon). A closed polygon of n points gives n·M^level points; an open one
 * gives the range t ∈ [L−1, n] where the basis sums to 1, (n−L+1)·M^level + 1 points.
 */
export function limitPoints(points: Points, mask: Mask, level: number, options?: CurveOptions): Float64Array {
  checkMask(mask);
  checkInteger(level, 'level', 0);
  const closed = closedOption(options);
  const n = checkPoints(points, mask, closed);
  const L = supportLength(mask);
  const grow = mask.dilation ** level;
  const count = closed ? n * grow : (n - L + 1) * grow + 1;
  const fineLength = lengthAfter(n, mask, level, closed);
  checkOutputSize(2 * Math.max(count, fineLength), `limitPoints at level ${level}`);
  checkWork(2 * (fineLength * stepTaps(mask) + count * (L + 1)), `limitPoints at level ${level}`);
  const phi = integerValues(mask);
  const fine = subdivideTimes(points, 2, mask, level, closed);
  const from = closed ? 0 : (L - 1) * grow;
  return checkFiniteOutput(applyLimitStencil(fine, 2, phi, closed, from, from + count - 1), 'limitPoints');
}
