import { integerValues, supportLength, type Mask, type Points } from '../core/index';
import { checkOutputSize } from '../core/internal/limits';
import { checkPoints } from '../core/limitPoints';
import { convolveRange } from '../core/internal/convolve';
import { sequenceLength, subdivisionStep } from '../core/internal/step';
import { createBufferPool, type BufferPool } from './bufferPool';

/** A limit curve together with the control polygons that led to it. */
export interface SubdividedCurve {
  /** Exact limit points γ(i / M^level), as limitPoints returns them. */
  readonly curve: Float64Array;
  /** The level-1 … level-k control polygons of (20). */
  readonly levels: Float64Array[];
}

/**
 * limitPoints(points, mask, level) and the first `count` ≤ level subdivision levels (20), subdividing
 * each level once: the curve is finished from the level-`count` polygon, γ(t) = Σ P^k_j φ(M^k t − j).
 * Results and scratch come from `pool`, so that a drag reuses the buffers the main thread hands back.
 */
export function subdividedCurve(
  points: Points,
  mask: Mask,
  level: number,
  count: number,
  closed: boolean,
  pool: BufferPool = createBufferPool(0),
): SubdividedCurve {
  const levels: Float64Array[] = [];
  let polygon = points;
  for (let j = 0; j < count; j++) {
    polygon = subdivisionStep(polygon, mask, { dim: 2, closed, out: pool.take(2 * sequenceLength(polygon.length / 2, mask, 1, closed)) });
    levels.push(polygon);
  }
  const start = closed || count === 0 ? polygon : interiorWindow(polygon, points.length / 2, mask, count);
  return { curve: limitCurve(start, mask, level - count, closed, pool), levels };
}

/** The same numbers as limitPoints(points, mask, level, { closed }) (19), with every array taken from `pool`. */
function limitCurve(points: Points, mask: Mask, level: number, closed: boolean, pool: BufferPool): Float64Array {
  const n = checkPoints(points, mask, closed);
  const L = supportLength(mask);
  const grow = mask.dilation ** level;
  const count = closed ? n * grow : (n - L + 1) * grow + 1;
  checkOutputSize(2 * Math.max(count, sequenceLength(n, mask, level, closed)), `limitPoints at level ${level}`);
  let fine = points;
  for (let j = 0; j < level; j++) {
    const next = subdivisionStep(fine, mask, { dim: 2, closed, out: pool.take(2 * sequenceLength(fine.length / 2, mask, 1, closed)) });
    if (fine !== points) pool.give(fine.buffer as ArrayBuffer);
    fine = next;
  }
  const from = closed ? 0 : (L - 1) * grow;
  const curve = convolveRange(fine, integerValues(mask), { dim: 2, closed, from, to: from + count - 1, out: pool.take(2 * count) });
  if (fine !== points) pool.give(fine.buffer as ArrayBuffer);
  return curve;
}

/**
 * The part of an open level-k polygon that the original parameter range t ∈ [L−1, n] uses: the
 * points j = (L−1)(M^k − 1) … M^k·n − 1. Its own range [L−1, n'] is then exactly that range, so the
 * tails where the zero-extended basis does not sum to 1 are neither computed nor returned.
 */
function interiorWindow(polygon: Float64Array, n: number, mask: Mask, k: number): Float64Array {
  const L = supportLength(mask);
  const grow = mask.dilation ** k;
  const first = (L - 1) * (grow - 1);
  const last = grow * n - 1;
  return polygon.subarray(2 * first, 2 * (last + 1));
}
