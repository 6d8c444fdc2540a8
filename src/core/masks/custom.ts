import { checkInteger } from '../internal/limits';
import { checkSumRule, supportLength } from '../support';
import type { Mask } from '../types';
import { MAX_CUSTOM_LENGTH, MAX_INTEGER_SUPPORT } from '../budgets';

/**
 * A mask from its coefficients a_0 … a_K and dilation M: φ(x) = Σ a_k φ(Mx − k). The coefficients must be at
 * least two finite numbers, M a whole number ≥ 2, and each phase must sum to 1 (Σ_k a_(Mk+r) = 1, the sum rule
 * that makes the shifts of φ add up to 1); the message of a refused mask shows the phase sums.
 */
export function customMask(coefficients: ArrayLike<number>, M: number): Mask {
  checkInteger(M, 'M', 2, 64);
  if (typeof coefficients !== 'object' || coefficients === null || typeof coefficients.length !== 'number') {
    throw new RangeError(`coefficients must be an array of numbers, got ${String(coefficients)}.`);
  }
  const length = coefficients.length;
  if (!(length >= 2)) throw new RangeError(`coefficients must hold at least 2 numbers, got ${length}.`);
  if (length > MAX_CUSTOM_LENGTH) throw new RangeError(`coefficients must hold at most ${MAX_CUSTOM_LENGTH} numbers, got ${length}.`);
  const a = new Float64Array(length);
  for (let k = 0; k < length; k++) {
    const v: unknown = coefficients[k];
    if (typeof v !== 'number' || !Number.isFinite(v)) throw new RangeError(`coefficients must be finite numbers; a_${k} is ${String(v)}.`);
    a[k] = v;
  }
  const mask: Mask = { coefficients: a, dilation: M };
  if (supportLength(mask) > MAX_INTEGER_SUPPORT) {
    const most = MAX_INTEGER_SUPPORT * (M - 1) + 1;
    throw new RangeError(`coefficients must hold at most ${most} numbers for M = ${M} (φ's support at most ${MAX_INTEGER_SUPPORT} long), got ${length}.`);
  }
  checkSumRule(mask, 'coefficients');
  return mask;
}
