/**
 * S⁻(v), the number of strict sign changes of a sequence (Pitolli (2)): entries with |v_i| ≤ tolerance
 * count as zeros and are skipped. A cyclic sequence also compares its last nonzero entry with its first.
 */
export function strictSignChanges(values: ArrayLike<number>, cyclic: boolean, tolerance: number): number {
  if (!(tolerance >= 0)) throw new RangeError(`tolerance must be a number ≥ 0, got ${String(tolerance)}.`);
  let first = 0;
  let last = 0;
  let changes = 0;
  for (let i = 0; i < values.length; i++) {
    const v = values[i]!;
    if (!(Math.abs(v) > tolerance)) continue;
    const sign = v > 0 ? 1 : -1;
    if (first === 0) first = sign;
    else if (sign !== last) changes++;
    last = sign;
  }
  return cyclic && first !== 0 && first !== last ? changes + 1 : changes;
}
