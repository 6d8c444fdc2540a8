/** No call may produce more than this many numbers: it would freeze the tab. */
export const MAX_VALUES = 2 ** 22;

/** Throws unless `count` values fit under the cap MAX_VALUES; `what` names the call in the message. */
export function checkOutputSize(count: number, what: string): void {
  if (!(count <= MAX_VALUES)) {
    throw new RangeError(`${what} would produce ${count} values, more than the cap of ${MAX_VALUES} (2^22); lower the level.`);
  }
}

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
