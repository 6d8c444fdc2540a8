import type { Mask } from './types';

/** Support length L = K/(M−1) of φ, for masks whose length fits a whole support. */
export function supportLength(mask: Mask): number {
  const K = mask.coefficients.length - 1;
  const M = mask.dilation;
  if (K < 1 || K % (M - 1) !== 0) {
    throw new RangeError(`mask length K + 1 = ${K + 1} must have K a positive multiple of M − 1 = ${M - 1}, so that φ has a whole support [0, K/(M−1)].`);
  }
  return K / (M - 1);
}

/** Whether a_k = a_(K−k) for all k, to rounding. */
export function isSymmetric(mask: Mask, tolerance = 1e-13): boolean {
  const a = mask.coefficients;
  const K = a.length - 1;
  for (let k = 0; k <= K; k++) if (Math.abs(a[k]! - a[K - k]!) > tolerance) return false;
  return true;
}

/** Throws unless Σ_k a_(Mk+r) = 1 for every residue r: the sum rule that makes Σ φ(x − k) = 1. */
export function checkSumRule(mask: Mask): void {
  const a = mask.coefficients;
  const M = mask.dilation;
  for (let r = 0; r < M; r++) {
    let s = 0;
    for (let k = r; k < a.length; k += M) s += a[k]!;
    if (!(Math.abs(s - 1) < 1e-9)) {
      throw new RangeError(`mask must satisfy the sum rule Σ a_(Mk+${r}) = 1, got ${s}: it has no normalised refinable function.`);
    }
  }
}

/** Throws unless the mask is well formed: an integer dilation 2 ≤ M ≤ 64 and at least two finite coefficients. */
export function checkMask(mask: Mask): void {
  const M = mask.dilation;
  if (!Number.isInteger(M) || M < 2 || M > 64) {
    throw new RangeError(`mask.dilation must be an integer in [2, 64], got ${String(M)}.`);
  }
  const a = mask.coefficients;
  if (a.length < 2) throw new RangeError(`mask.coefficients must hold at least 2 numbers, got ${a.length}.`);
  for (let k = 0; k < a.length; k++) {
    if (!Number.isFinite(a[k])) throw new RangeError(`mask.coefficients must be finite; a_${k} is ${a[k]}.`);
  }
}
