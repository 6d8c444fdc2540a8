/**
 * An independent B-spline evaluator for tests: the clamped knot vector, the Cox–de Boor recursion
 * for the basis, and de Boor's algorithm for curve points. It shares no code with src/core.
 */

/** Knots on [α, β] for degree m: α and β each repeated m + 1 times, the integers between once. */
export function clampedKnots(m: number, alpha: number, beta: number): number[] {
  const inner = Array.from({ length: beta - alpha - 1 }, (_, i) => alpha + 1 + i);
  return [...Array<number>(m + 1).fill(alpha), ...inner, ...Array<number>(m + 1).fill(beta)];
}

/** The knot span μ with t_μ ≤ x < t_(μ+1); at the last knot, the last non-empty span. */
function span(knots: number[], m: number, x: number): number {
  const last = knots.length - m - 2;
  for (let mu = m; mu < last; mu++) if (x < knots[mu + 1]!) return mu;
  return last;
}

/** All N_(i,m)(x), i = 0 … knots.length − m − 2, by the Cox–de Boor recursion (0/0 read as 0). */
export function bsplineBasis(knots: number[], m: number, x: number): number[] {
  const mu = span(knots, m, x);
  let N: number[] = knots.slice(0, -1).map((_, i) => (i === mu ? 1 : 0));
  for (let p = 1; p <= m; p++) {
    const next: number[] = [];
    for (let i = 0; i + p + 1 < knots.length; i++) {
      const t = (j: number) => knots[j]!;
      const left = t(i + p) > t(i) ? ((x - t(i)) / (t(i + p) - t(i))) * N[i]! : 0;
      const right = t(i + p + 1) > t(i + 1) ? ((t(i + p + 1) - x) / (t(i + p + 1) - t(i + 1))) * N[i + 1]! : 0;
      next.push(left + right);
    }
    N = next;
  }
  return N;
}

/** The point Σ P_i N_(i,m)(x) by de Boor's algorithm; P is [x0, y0, x1, y1, …]. */
export function deBoorPoint(knots: number[], m: number, P: ArrayLike<number>, x: number): [number, number] {
  const mu = span(knots, m, x);
  const d = Array.from({ length: m + 1 }, (_, r) => [P[2 * (mu - m + r)]!, P[2 * (mu - m + r) + 1]!]);
  for (let r = 1; r <= m; r++) {
    for (let j = m; j >= r; j--) {
      const i = mu - m + j;
      const a = (x - knots[i]!) / (knots[i + m - r + 1]! - knots[i]!);
      d[j] = [(1 - a) * d[j - 1]![0]! + a * d[j]![0]!, (1 - a) * d[j - 1]![1]! + a * d[j]![1]!];
    }
  }
  return [d[m]![0]!, d[m]![1]!];
}
