import { describe, expect, it } from 'vitest';
import { bBasisBlocks, bBasisMatrix, blendingBBasis } from '../../../src/core/bbasis';
import { blockValues } from '../../../src/core/internal/blendingCurve';
import { bsplineMask } from '../../../src/core/masks/bspline';
import { bsplineBasis, clampedKnots } from './deBoor';
import { add, binom, bsplineValue, div, mul, ONE, q, sub, toNumber, ZERO, type Q } from './exact';

/** The clamped B-spline basis on [α, β] at a rational x in [α, β), by the Cox–de Boor recursion in exact arithmetic. */
function clampedBasisExact(m: number, alpha: number, beta: number, x: Q): Q[] {
  const t = clampedKnots(m, alpha, beta);
  const atLeast = (k: number) => x.n >= BigInt(k) * x.d;
  const ratio = (a: Q, from: number, to: number): Q => div(a, q(to - from));
  let N = t.slice(0, -1).map((_, i) => (atLeast(t[i]!) && !atLeast(t[i + 1]!) ? ONE : ZERO));
  for (let p = 1; p <= m; p++) {
    N = N.slice(0, -1).map((_, i) => {
      const left = t[i + p]! > t[i]! ? mul(ratio(sub(x, q(t[i]!)), t[i]!, t[i + p]!), N[i]!) : ZERO;
      const right = t[i + p + 1]! > t[i + 1]! ? mul(ratio(sub(q(t[i + p + 1]!), x), t[i + 1]!, t[i + p + 1]!), N[i + 1]!) : ZERO;
      return add(left, right);
    });
  }
  return N;
}

/** X with X·A = B, in exact arithmetic (A square and invertible), by Gauss–Jordan on the columns. */
function solveRight(A: Q[][], B: Q[][]): Q[][] {
  const n = A.length;
  // X·A = B ⇔ Aᵀ·Xᵀ = Bᵀ: eliminate on [Aᵀ | Bᵀ].
  const rows = Array.from({ length: n }, (_, i) => [...A.map((row) => row[i]!), ...B.map((row) => row[i]!)]);
  for (let c = 0; c < n; c++) {
    const p = rows.findIndex((row, r) => r >= c && row[c]!.n !== 0n);
    [rows[c], rows[p]] = [rows[p]!, rows[c]!];
    const pivot = rows[c]!;
    const scaled = pivot.map((v) => div(v, pivot[c]!));
    rows[c] = scaled;
    rows.forEach((row, r) => {
      if (r === c || row[c]!.n === 0n) return;
      const f = row[c]!;
      rows[r] = row.map((v, k) => sub(v, mul(f, scaled[k]!)));
    });
  }
  return B.map((_, i) => rows.map((row) => row[n + i]!));
}

const degrees = [15, 18, 20, 25];

describe('blendingBBasis for B-spline masks of high degree', () => {
  describe.each(degrees)('N = %i', (N) => {
    it.each([
      [2, 0, 1],
      [2, 0, 4],
      [3, -2, 3],
      [2, 0, 2 * N + 5],
    ])('with M = %i on [%i, %i] equals the clamped B-spline basis (Cox–de Boor), sums to 1, is ≥ 0 and interpolates the ends', (M, alpha, beta) => {
      const level = beta - alpha > 10 ? 1 : M === 2 ? 3 : 2;
      const { x, basis } = blendingBBasis(bsplineMask(N, M), alpha, beta, level);
      const n = beta - alpha + N;
      const knots = clampedKnots(N, alpha, beta);
      expect(basis.length).toBe(n);
      x.forEach((xg, g) => {
        const expected = bsplineBasis(knots, N, xg);
        let sum = 0;
        basis.forEach((b, i) => {
          expect(Math.abs(b[g]! - expected[i]!)).toBeLessThan(1e-13);
          expect(b[g]!).toBeGreaterThanOrEqual(0);
          sum += b[g]!;
        });
        expect(Math.abs(sum - 1)).toBeLessThan(1e-14);
      });
      const last = x.length - 1;
      basis.forEach((b, i) => {
        expect(b[0]).toBe(i === 0 ? 1 : 0);
        expect(b[last]).toBe(i === n - 1 ? 1 : 0);
      });
    });

    it('on [0, 1] is the Bernstein basis C(N, i) x^i (1 − x)^(N−i), checked in exact rationals', () => {
      const { x, basis } = blendingBBasis(bsplineMask(N, 2), 0, 1, 4);
      x.forEach((_, g) => {
        const xq = q(g, 16);
        for (let i = 0; i <= N; i++) {
          const expected = mul(q(binom(N, i)), mul(q(xq.n ** BigInt(i), xq.d ** BigInt(i)), q((xq.d - xq.n) ** BigInt(N - i), xq.d ** BigInt(N - i))));
          expect(Math.abs(basis[i]![g]! - toNumber(expected))).toBeLessThan(1e-14);
        }
      });
    });
  });

  it('C for N = 18 on [0, 2] equals the exact C = B·U⁻¹ from collocation in rationals, entry by entry to 1e-13 relative', () => {
    const [m, alpha, beta] = [18, 0, 2];
    const n = beta - alpha + m;
    // Schoenberg–Whitney holds for these points, so the collocation matrices are invertible.
    const points = Array.from({ length: n }, (_, k) => q((2 * k + 1) * (beta - alpha), 2 * n));
    const U = Array.from({ length: n }, (_, j) => points.map((x) => bsplineValue(m, sub(x, q(alpha - m + j)))));
    const basisAt = points.map((x) => clampedBasisExact(m, alpha, beta, x));
    const B = Array.from({ length: n }, (_, i) => basisAt.map((values) => values[i]!));
    const exact = solveRight(U, B);
    const C = bBasisMatrix(bsplineMask(m, 2), alpha, beta);
    exact.forEach((row, i) =>
      row.forEach((v, j) => {
        const e = toNumber(v);
        expect(Math.abs(C[i]![j]! - e)).toBeLessThanOrEqual(1e-13 * Math.abs(e));
      }),
    );
  });

  it('for every N = 0 … 39 the B-basis on [0, 2] sums to 1, is ≥ 0 and interpolates the ends; N = 39 gives L = 40, the cap', () => {
    for (let N = 0; N <= 39; N++) {
      const { basis } = blendingBBasis(bsplineMask(N, 2), 0, 2, 3);
      const last = basis[0]!.length - 1;
      for (let g = 0; g <= last; g++) {
        expect(Math.abs(basis.reduce((s, b) => s + b[g]!, 0) - 1)).toBeLessThan(1e-14);
        for (const b of basis) expect(b[g]!).toBeGreaterThanOrEqual(0);
      }
      expect(basis[0]![0]).toBe(1);
      expect(basis[basis.length - 1]![last]).toBe(1);
    }
    expect(() => blendingBBasis(bsplineMask(40, 2), 0, 2, 3)).toThrow(/support L must be at most 40/);
  });

  it('bBasisBlocks for N = 18: its steps and scales, replayed on exact φ samples near both ends, give the clamped basis', () => {
    const [m, alpha, beta] = [18, 0, 40];
    const blocks = bBasisBlocks(bsplineMask(m, 2), alpha, beta, { totallyPositive: true });
    const knots = clampedKnots(m, alpha, beta);
    for (const x of [0.25, 0.5, 1.5, 38.5, 39.75]) {
      // u_j(x) = B_m(x − (α − m) − j), exactly.
      const u = (j: number) => toNumber(bsplineValue(m, sub(q(x * 4, 4), q(alpha - m + j))));
      const expected = bsplineBasis(knots, m, x);
      for (const block of blocks.blocks) {
        const values = blockValues(block, new Float64Array(block.rows.length), u);
        values.forEach((v, r) => expect(Math.abs(v - expected[block.start + r]!)).toBeLessThan(1e-9));
      }
    }
  });
});
