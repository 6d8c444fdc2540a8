import { SUM_RULE_TOLERANCE } from './internal/maskShape';
import { nonzeroRange } from './internal/polynomial';
import type { CheckedMask, Mask } from './types';

// The mask's shape lives on core's floor, which needs it too; these are its public names.
export { isSymmetric, phaseGrowth, SUM_RULE_TOLERANCE, supportLength } from './internal/maskShape';

/** The support [i0/(M−1), i1/(M−1)] of φ from the first and last non-zero coefficients a_i0, a_i1. */
export function supportInterval(mask: Mask): [number, number] {
  const { low, high } = nonzeroRange(mask.coefficients);
  const M = mask.dilation;
  if (low < 0) return [0, 0];
  return [low / (M - 1), high / (M - 1)];
}

/** Σ_k a_(Mk+r) for r = 0 … M−1. */
export function phaseSums(coefficients: ArrayLike<number>, M: number): number[] {
  const sums = new Array<number>(M).fill(0);
  for (let k = 0; k < coefficients.length; k++) sums[k % M]! += coefficients[k]!;
  return sums;
}

/** Whether every phase sums to 1 (to SUM_RULE_TOLERANCE). */
export function satisfiesSumRule(coefficients: ArrayLike<number>, M: number): boolean {
  return phaseSums(coefficients, M).every((s) => Math.abs(s - 1) <= SUM_RULE_TOLERANCE);
}

/** The phase sums written out, "a_0 + a_2 + … = 0.75, a_1 + a_3 + … = 1.25", for messages. */
export function phaseSumsText(coefficients: ArrayLike<number>, M: number): string {
  return phaseSums(coefficients, M)
    .map((s, r) => {
      const terms = [r, r + M].filter((k) => k < coefficients.length).map((k) => `a_${k}`);
      const more = r + 2 * M < coefficients.length ? ' + …' : '';
      return `${terms.join(' + ')}${more} = ${Number(s.toPrecision(12))}`;
    })
    .join(', ');
}

/** Throws unless Σ_k a_(Mk+r) = 1 for every residue r: the sum rule that makes Σ φ(x − k) = 1. */
export function checkSumRule(mask: Mask, name = 'mask'): void {
  if (!satisfiesSumRule(mask.coefficients, mask.dilation)) {
    throw new RangeError(
      `${name} must satisfy the sum rule (each phase Σ_k a_(Mk+r) sums to 1), got ${phaseSumsText(mask.coefficients, mask.dilation)}: it has no normalised refinable function.`,
    );
  }
}

/**
 * The mask, checked: throws unless it is well formed (an integer dilation 2 ≤ M ≤ 64 and at least two finite
 * coefficients). The one producer of a CheckedMask: a public function calls it once and passes the result inward.
 */
export function checkMask(mask: Mask, name = 'mask'): CheckedMask {
  if (typeof mask !== 'object' || mask === null) throw new RangeError(`${name} must be an object { coefficients, dilation }, got ${String(mask)}.`);
  const M = mask.dilation;
  if (typeof M !== 'number' || !Number.isInteger(M) || M < 2 || M > 64) {
    throw new RangeError(`${name}.dilation must be an integer in [2, 64], got ${String(M)}.`);
  }
  const a: unknown = mask.coefficients;
  if (!(a instanceof Float64Array)) throw new RangeError(`${name}.coefficients must be a Float64Array.`);
  if (a.length < 2) throw new RangeError(`${name}.coefficients must hold at least 2 numbers, got ${a.length}.`);
  for (let k = 0; k < a.length; k++) {
    if (!Number.isFinite(a[k])) throw new RangeError(`${name}.coefficients must be finite; a_${k} is ${a[k]}.`);
  }
  return mask as CheckedMask;
}
