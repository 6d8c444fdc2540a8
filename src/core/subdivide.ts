import { checkPoints, controlPolygon, type Ends } from './curve';
import { interpolationMask } from './interpolationMask';
import { checkFiniteOutput, checkFinitePoints, checkInteger, checkOut, checkPointShape, closedOption } from './internal/limits';
import { checkOutputSize, checkWork } from './budgetChecks';
import { sequenceLength, subdivisionStep } from './internal/step';
import { checkMask, phaseGrowth } from './support';
import type { CurveOptions, Mask, Points } from './types';

/** Options of subdivideOnce: whether the polygon is closed, and optionally where to write. */
export interface SubdivideOptions extends CurveOptions {
  /** A Float64Array of the right length to write into, for reuse (it must not share memory with the points). */
  readonly out?: Float64Array | undefined;
}

/**
 * One step of the algorithm (20) on planar points [x0, y0, x1, y1, …]; into `options.out` when given.
 * `options` left out: an open polygon.
 */
export function subdivideOnce(points: Points, given: Mask, options?: SubdivideOptions): Float64Array {
  const mask = checkMask(given);
  const closed = closedOption(options);
  const n = checkPointShape(points, 1);
  const length = sequenceLength(n, mask, 1, closed) * 2;
  checkOutputSize(length, 'subdivideOnce');
  checkWork(length * Math.ceil(mask.coefficients.length / mask.dilation), 'subdivideOnce');
  const out = options?.out;
  if (out !== undefined) {
    if (!(out instanceof Float64Array)) throw new RangeError('options.out must be a Float64Array.');
    checkOut(out, length, [points]);
  }
  // A step grows max |P| by at most the largest phase sum of |a_k|: when that stays finite, no output scan.
  const largest = checkFinitePoints(points);
  const result = subdivisionStep(points, mask, { dim: 2, closed, out });
  return largest * phaseGrowth(mask) < 1e300 ? result : checkFiniteOutput(result, 'subdivideOnce');
}

/** subdivideOnce under the name the README and issue 12 first gave it: one step of (20). */
export const subdivide = subdivideOnce;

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
export function subdivideLevels(points: Points, given: Mask, count: number, options: LevelsOptions): Float64Array[] {
  const mask = checkMask(given);
  const closed = closedOption(options);
  const { ends = 'free', out = [] } = options;
  checkInteger(count, 'count', 0);
  // Interpolated ends refine Q with the mask whose zero end coefficients are dropped (see controlPolygon).
  const step = !closed && ends === 'interpolate' ? interpolationMask(mask) : mask;
  const n = checkPoints(points, step, closed);
  const values = levelsValueCount(n, step, count, closed);
  checkOutputSize(values, `subdivideLevels to level ${count}`);
  checkWork(values * Math.ceil(step.coefficients.length / step.dilation), `subdivideLevels to level ${count}`);
  const levels: Float64Array[] = [];
  let polygon = controlPolygon(points, mask, { closed, ends });
  for (let k = 1; k <= count; k++) {
    polygon = subdivisionStep(polygon, step, { dim: 2, closed, out: out[k - 1] });
    levels.push(polygon);
  }
  if (levels.length > 0) checkFiniteOutput(levels[levels.length - 1]!, 'subdivideLevels');
  return levels;
}

/** Numbers in the level-1 … level-`count` polygons of n control points together, as subdivideLevels makes them. */
export function levelsValueCount(n: number, given: Mask, count: number, closed: boolean): number {
  const mask = checkMask(given);
  let total = 0;
  for (let k = 1; k <= count; k++) total += 2 * sequenceLength(n, mask, k, closed);
  return total;
}
