/** Binomial coefficient C(n, k); 0 outside 0 ≤ k ≤ n. Exact while C(n, k) < 2^53. */
export function binomial(n: number, k: number): number {
  if (k < 0 || k > n) return 0;
  const j = Math.min(k, n - k);
  let c = 1;
  // Each partial product is itself a binomial coefficient, so the division is exact.
  for (let i = 1; i <= j; i++) c = (c * (n - j + i)) / i;
  return c;
}
