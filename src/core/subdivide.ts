import { checkOutputSize } from './internal/limits';
import { sequenceLength, subdivisionStep } from './internal/step';
import type { CurveOptions, Mask, Points } from './types';

/** Options of subdivideOnce: whether the polygon is closed, and optionally where to write. */
export interface SubdivideOptions extends CurveOptions {
  /** A Float64Array of the right length to write into, for reuse (it must not share memory with the points). */
  readonly out?: Float64Array;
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
  if (out !== undefined) {
    if (out.length !== length) throw new RangeError(`out must have length ${length} (the output's), got ${out.length}.`);
    if (out.buffer === points.buffer) throw new RangeError('out must not share memory with points.');
  }
  return subdivisionStep(points, mask, { dim: 2, closed: options.closed, out });
}
