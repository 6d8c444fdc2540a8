/** Sign changes of the first and second differences: how often a sampled function turns (monotonicity, convexity). */
export interface DifferenceSignChanges {
  readonly first: number;
  readonly second: number;
}

/**
 * Relative size below which a difference counts as zero. Rounding leaves about ε·max|y| in the differences of
 * exactly reproduced data (a line has second differences of that size), far below any real bend on the grids used.
 */
export const ZERO_DIFFERENCE = 1e-9;

/** The forward differences Δ^order y (new array; `order` ≥ 0, an integer). */
export function differences(values: ArrayLike<number>, order: number): Float64Array {
  if (!Number.isInteger(order) || order < 0) throw new RangeError(`order must be an integer ≥ 0, got ${String(order)}.`);
  let current = Float64Array.from(values);
  for (let k = 0; k < order && current.length > 0; k++) {
    current = current.subarray(1).map((v, i) => v - current[i]!);
  }
  return current;
}

/** How many times the sign of the sequence changes, skipping the entries with |v| ≤ tolerance (they count as zero). */
export function signChanges(values: ArrayLike<number>, tolerance = 0): number {
  if (!(tolerance >= 0)) throw new RangeError(`tolerance must be a number ≥ 0, got ${String(tolerance)}.`);
  let changes = 0;
  let last = 0;
  for (let i = 0; i < values.length; i++) {
    const v = values[i]!;
    if (Number.isNaN(v)) throw new RangeError(`values must not contain NaN; values[${i}] is NaN.`);
    if (Math.abs(v) <= tolerance) continue;
    const sign = Math.sign(v);
    if (last !== 0 && sign !== last) changes++;
    last = sign;
  }
  return changes;
}

/**
 * Sign changes of Δy and Δ²y for samples y on an even grid, with differences under ZERO_DIFFERENCE·max|y| taken as
 * zero: 0 changes of Δy means monotone, 0 changes of Δ²y means convex or concave.
 */
export function differenceSignChanges(values: ArrayLike<number>): DifferenceSignChanges {
  let scale = 0;
  for (let i = 0; i < values.length; i++) scale = Math.max(scale, Math.abs(values[i]!));
  const tolerance = ZERO_DIFFERENCE * scale;
  return { first: signChanges(differences(values, 1), tolerance), second: signChanges(differences(values, 2), tolerance) };
}
