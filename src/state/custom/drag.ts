/** Coefficient a_`index` dragged to `value`; with `symmetric`, its mirror image a_(K−index) moves with it. */
export interface CoefficientDrag {
  readonly index: number;
  readonly value: number;
  readonly symmetric: boolean;
}

/**
 * The coefficients after a_k is set to `value`, with the sum rule kept: what a_k gains, the other coefficients
 * of its phase (indices ≡ k mod M) give up in equal shares. With `symmetric`, a_(K−k) moves with a_k, and the
 * shares are taken from coefficients other than these two, which keeps a symmetric mask symmetric. Returns
 * null when a phase has nothing left to give (its only coefficient must stay 1, as in an interpolatory mask).
 */
export function dragCoefficient(a: readonly number[], M: number, { index: k, value, symmetric }: CoefficientDrag): number[] | null {
  const K = a.length - 1;
  if (!Number.isInteger(k) || k < 0 || k > K || !Number.isFinite(value)) return null;
  const moved = symmetric ? new Set([k, K - k]) : new Set([k]);
  const next = [...a];
  for (const j of moved) next[j] = value;
  for (const r of new Set([...moved].map((j) => j % M))) {
    const phase = next.map((_, j) => j).filter((j) => j % M === r);
    const free = phase.filter((j) => !moved.has(j));
    const deficit = 1 - phase.reduce((s, j) => s + next[j]!, 0);
    if (deficit === 0) continue;
    if (free.length === 0) return null;
    for (const j of free) next[j]! += deficit / free.length;
  }
  return next;
}

/** Whether the mask reads the same backwards, to rounding: dragging then keeps it so by default. */
export function isSymmetricList(a: readonly number[]): boolean {
  return a.every((v, k) => Math.abs(v - a[a.length - 1 - k]!) <= 1e-12 * Math.max(1, Math.abs(v)));
}
