import { limitPoints, supportLength, type Mask, type Points } from '../core/index';
import { subdivideSequence } from '../core/subdivide';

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
 */
export function subdividedCurve(points: Points, mask: Mask, level: number, count: number, closed: boolean): SubdividedCurve {
  const levels: Float64Array[] = [];
  let polygon = points;
  for (let j = 0; j < count; j++) {
    polygon = subdivideSequence(polygon, 2, mask, closed);
    levels.push(polygon);
  }
  const rest = level - count;
  if (closed || count === 0) return { curve: limitPoints(polygon, mask, rest, { closed }), levels };
  return { curve: limitPoints(interiorWindow(polygon, points.length / 2, mask, count), mask, rest, { closed }), levels };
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
