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
