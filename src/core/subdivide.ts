import { checkPoints, controlPolygon, type Ends } from './curve';
import { checkInteger, checkOut, checkOutputSize } from './internal/limits';
import { sequenceLength, subdivisionStep } from './internal/step';
import type { CurveOptions, Mask, Points } from './types';

/** Options of subdivideOnce: whether the polygon is closed, and optionally where to write. */
export interface SubdivideOptions extends CurveOptions {
  /** A Float64Array of the right length to write into, for reuse (it must not share memory with the points). */
  readonly out?: Float64Array | undefined;
}

/** One step of the algorithm (20) on planar points [x0, y0, x1, y1, …]; into `options.out` when given. */
export function subdivideOnce(points: Points, mask: Mask, options: SubdivideOptions): Float64Array {
  const n = points.length / 2;
  if (!Number.isInteger(n) || n < 1) {
    throw new RangeError(`points must hold x, y pairs (an even, non-zero length), got length ${points.length}.`);
  }
  const length = sequenceLength(n, mask, 1, options.closed) * 2;
  checkOutputSize(length, 'subdivideOnce');
  const { out } = options;
  if (out !== undefined) checkOut(out, length, [points]);
  return subdivisionStep(points, mask, { dim: 2, closed: options.closed, out });
}

/** Options of subdivideLevels: the curve's kind, and arrays to reuse. */
export interface LevelsOptions extends CurveOptions {
  /** Open curves only: the polygons of interpolated ends are those of Q = Cᵀ P (see controlPolygon). */
  readonly ends?: Ends;
  /** out[k − 1] is written into when it has the length of the level-k polygon. */
  readonly out?: readonly Float64Array[];
}

/**
 * The level-1 … level-`count` control polygons (20) of a curve: the polygons that converge to what
 * curvePoints(points, mask, level, options) draws. Each is a new array unless options.out gives one.
 */
export function subdivideLevels(points: Points, mask: Mask, count: number, options: LevelsOptions): Float64Array[] {
  const { closed, ends = 'free', out = [] } = options;
  checkInteger(count, 'count', 0);
  const n = checkPoints(points, mask, closed);
  checkOutputSize(levelsValueCount(n, mask, count, closed), `subdivideLevels to level ${count}`);
  const levels: Float64Array[] = [];
  let polygon = controlPolygon(points, mask, { closed, ends });
  for (let k = 1; k <= count; k++) {
    polygon = subdivisionStep(polygon, mask, { dim: 2, closed, out: out[k - 1] });
    levels.push(polygon);
  }
  return levels;
}

/** Numbers in the level-1 … level-`count` polygons of n control points together, as subdivideLevels makes them. */
export function levelsValueCount(n: number, mask: Mask, count: number, closed: boolean): number {
  let total = 0;
  for (let k = 1; k <= count; k++) total += 2 * sequenceLength(n, mask, k, closed);
  return total;
}
