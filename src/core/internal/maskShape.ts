import type { Mask } from './types';

/** Tolerance of the sum rule: a phase whose sum is within this of 1 counts as 1. */
export const SUM_RULE_TOLERANCE = 1e-9;

/**
 * L = ⌈K/(M−1)⌉ for a mask a_0 … a_K: φ lives on [0, K/(M−1)] ⊆ [0, L], so φ is sampled on [0, L], and an
 * open curve needs L control points. For the papers' masks K/(M−1) is whole; other masks are read as
 * padded with zeros up to a_((M−1)L).
 */
export function supportLength(mask: Mask): number {
  const K = mask.coefficients.length - 1;
  return Math.max(1, Math.ceil(K / (mask.dilation - 1)));
}

/** Whether a_k = a_(K−k) for all k, to rounding. */
export function isSymmetric(mask: Mask, tolerance = 1e-13): boolean {
  const a = mask.coefficients;
  const K = a.length - 1;
  for (let k = 0; k <= K; k++) if (Math.abs(a[k]! - a[K - k]!) > tolerance) return false;
  return true;
}

/** max_r Σ_t |a_(r+Mt)|: the most one step can multiply the size of finite data by. */
export function phaseGrowth(mask: Mask): number {
  const a = mask.coefficients;
  const M = mask.dilation;
  let growth = 0;
  for (let r = 0; r < M; r++) {
    let sum = 0;
    for (let k = r; k < a.length; k += M) sum += Math.abs(a[k]!);
    growth = Math.max(growth, sum);
  }
  return growth;
}
