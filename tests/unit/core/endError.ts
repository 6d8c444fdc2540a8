/**
 * How far an open curve misses the end points of its polygon P: the larger of |γ(start) − P_0| and
 * |γ(end) − P_(n−1)|, relative to the polygon's largest coordinate.
 */
export function endError(P: Float64Array, curve: Float64Array): number {
  const n = P.length / 2;
  const size = Math.max(...Array.from(P, Math.abs));
  const start = Math.hypot(curve[0]! - P[0]!, curve[1]! - P[1]!);
  const end = Math.hypot(curve[curve.length - 2]! - P[2 * n - 2]!, curve[curve.length - 1]! - P[2 * n - 1]!);
  return Math.max(start, end) / size;
}
