import type { CurveOptions, Points } from './types';

/** Throws unless `value` is an integer in [min, max]; the message names the parameter `name` and the range. */
export function checkInteger(value: number, name: string, min: number, max = Number.MAX_SAFE_INTEGER): void {
  if (!Number.isInteger(value) || value < min || value > max) {
    const range = max === Number.MAX_SAFE_INTEGER ? `an integer ≥ ${min}` : `an integer in [${min}, ${max}]`;
    throw new RangeError(`${name} must be ${range}, got ${String(value)}.`);
  }
}

/** Throws unless `value` is a finite number; the message names the parameter `name`. */
export function checkFinite(value: number, name: string): void {
  if (!Number.isFinite(value)) {
    throw new RangeError(`${name} must be a finite number, got ${String(value)}.`);
  }
}

/** Throws unless `out` has `length` numbers and shares no memory with the inputs. */
export function checkOut(out: Float64Array, length: number, inputs: readonly (Float64Array | undefined)[]): void {
  if (out.length !== length) throw new RangeError(`out must have length ${length} (the output's), got ${out.length}.`);
  if (inputs.some((input) => input?.buffer === out.buffer)) throw new RangeError('out must not share memory with the inputs.');
}

/** Throws unless `value` is true or false; the message names the parameter `name`. */
export function checkBoolean(value: unknown, name: string): asserts value is boolean {
  if (typeof value !== 'boolean') throw new RangeError(`${name} must be true or false, got ${String(value)}.`);
}

/** Throws unless `value` is a function; the message names the parameter `name`. */
export function checkFunction(value: unknown, name: string): void {
  if (typeof value !== 'function') throw new RangeError(`${name} must be a function, got ${typeof value}.`);
}

/** Throws unless every value is finite: finite input whose sums overflow (huge points, a mask whose cascade explodes). */
export function checkFiniteOutput(values: Float64Array, what: string): Float64Array {
  for (let i = 0; i < values.length; i++) {
    if (!Number.isFinite(values[i])) {
      throw new RangeError(`${what} overflows: its values pass ±1.8e308 (the points are too large, or the mask's cascade grows too fast).`);
    }
  }
  return values;
}

/** `options.closed`, checked; an open polygon when options are left out. */
export function closedOption(options: CurveOptions | undefined): boolean {
  if (options === undefined) return false;
  if (typeof options !== 'object' || options === null) throw new RangeError(`options must be an object { closed: boolean }, got ${String(options)}.`);
  checkBoolean(options.closed, 'options.closed');
  return options.closed;
}

/** Throws unless `points` is a Float64Array of at least `min` x, y pairs; returns the number of pairs. */
export function checkPointShape(points: Points, min: number, name = 'points'): number {
  if (!(points instanceof Float64Array)) throw new RangeError(`${name} must be a Float64Array [x0, y0, x1, y1, …].`);
  if (points.length % 2 !== 0) throw new RangeError(`${name} must hold x, y pairs (an even length), got length ${points.length}.`);
  const n = points.length / 2;
  if (n < min) throw new RangeError(`${name} must hold at least ${min} x, y pair${min === 1 ? '' : 's'}, got ${n}.`);
  return n;
}

/** Throws unless `points` is a Float64Array of at least `min` finite x, y pairs; returns the number of pairs. */
export function checkPointArray(points: Points, min: number, name = 'points'): number {
  const n = checkPointShape(points, min, name);
  checkFinitePoints(points, name);
  return n;
}

/**
 * A bound on max |v| of finite `points`, which it checks on the way. √(Σ v²) bounds max |v|, and the sum is NaN
 * or ∞ when some v is not finite, so one branch-free pass serves both; only then are the values looked at one by one.
 */
export function checkFinitePoints(points: Float64Array, name = 'points'): number {
  const squares = sumOfSquares(points);
  // The floor covers values whose squares underflow to 0 (|v| < 2^-537).
  if (squares < Infinity) return Math.sqrt(squares) + 2 ** -500;
  const i = points.findIndex((v) => !Number.isFinite(v));
  if (i >= 0) throw new RangeError(`${name} must be finite numbers; entry ${i} is ${points[i]}.`);
  return points.reduce((largest, v) => Math.max(largest, Math.abs(v)), 0);
}

/** Σ v², in four lanes so that the adds do not wait on one another. */
function sumOfSquares(values: Float64Array): number {
  let s0 = 0;
  let s1 = 0;
  let s2 = 0;
  let s3 = 0;
  const whole = values.length - (values.length % 4);
  let i = 0;
  for (; i < whole; i += 4) {
    const v0 = values[i]!;
    const v1 = values[(i + 1) | 0]!;
    const v2 = values[(i + 2) | 0]!;
    const v3 = values[(i + 3) | 0]!;
    s0 += v0 * v0;
    s1 += v1 * v1;
    s2 += v2 * v2;
    s3 += v3 * v3;
  }
  for (; i < values.length; i++) s0 += values[i]! * values[i]!;
  return s0 + s1 + s2 + s3;
}
