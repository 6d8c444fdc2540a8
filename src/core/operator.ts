import { checkedIntegerValues } from './integerValues';
import { checkFinite, checkFiniteOutput, checkFunction, checkInteger } from './internal/limits';
import { checkOutputSize, checkWork } from './budgetChecks';
import { convolveRange } from './internal/convolve';
import { sequenceLength, subdivideToLevel } from './internal/step';
import { checkMask, supportLength } from './support';
import type { Mask, Samples } from './types';

/**
 * The shape-preserving operator (22), (28): (S f)(x) = Σ_k f(ξ_k) φ(x − k) with ξ_k = k + L/2,
 * exactly (to rounding) at the grid points x = i / M^level in [a, b], by the subdivision (23) of f(ξ_k)
 * and the limit stencil.
 */
export function operatorValues(
  f: (x: number) => number,
  given: Mask,
  level: number,
  interval: readonly [number, number],
): Samples {
  checkFunction(f, 'f');
  const mask = checkMask(given);
  checkInteger(level, 'level', 0);
  if (!Array.isArray(interval) || interval.length !== 2) throw new RangeError('interval must be an array [a, b] of two numbers.');
  const [a, b] = interval;
  checkFinite(a, 'a');
  checkFinite(b, 'b');
  if (!(a < b)) throw new RangeError(`the interval [a, b] must have a < b, got a = ${a}, b = ${b}.`);
  const M = mask.dilation;
  const L = supportLength(mask);
  const grid = M ** level;
  const [first, last] = gridRange(a, b, grid);
  const count = Math.max(0, last - first + 1);
  // Only the shifts φ(x − k) with k in [⌊a⌋ − L, ⌈b⌉] can be nonzero on [a, b].
  const k0 = Math.floor(a) - L;
  const n = Math.ceil(b) - k0 + 1;
  const fineLength = sequenceLength(n, mask, level, false);
  checkOutputSize(Math.max(2 * count, fineLength), `operatorValues at level ${level} on [${a}, ${b}]`);
  checkWork(fineLength * Math.ceil(mask.coefficients.length / M) * 2 + count * (L + 1), `operatorValues at level ${level} on [${a}, ${b}]`);
  const phi = checkedIntegerValues(mask);
  const samples = new Float64Array(n);
  for (let j = 0; j < n; j++) {
    const xi = k0 + j + L / 2;
    const value = f(xi);
    if (!Number.isFinite(value)) {
      throw new RangeError(`f(ξ_k) must be finite at every ξ_k = k + L/2; f(${xi}) = ${String(value)} (k = ${k0 + j}).`);
    }
    samples[j] = value;
  }
  const x = Float64Array.from({ length: count }, (_, i) => (first + i) / grid);
  if (count === 0) return { x, y: new Float64Array(0) };
  const fine = subdivideToLevel(samples, mask, level, { dim: 1, closed: false });
  const offset = k0 * grid;
  return { x, y: checkFiniteOutput(convolveRange(fine, phi, { dim: 1, closed: false, from: first - offset, to: last - offset }), 'operatorValues') };
}

/** The first and last i with a ≤ i / grid ≤ b, corrected for the rounding of a·grid. */
function gridRange(a: number, b: number, grid: number): [number, number] {
  let first = Math.ceil(a * grid);
  if ((first - 1) / grid >= a) first--;
  if (first / grid < a) first++;
  let last = Math.floor(b * grid);
  if ((last + 1) / grid <= b) last++;
  if (last / grid > b) last--;
  return [first, last];
}
