import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { realEigenpairs, realSchur } from '../../../src/core/eigen';
import { bsplineMask } from '../../../src/core/masks/bspline';
import { solve } from '../../../src/core/internal/linalg';

const matrix = (rows: number[][]) => rows.map((row) => Float64Array.from(row));

function residual(A: Float64Array[], value: number, vector: Float64Array): number {
  let worst = 0;
  A.forEach((row, i) => {
    let s = 0;
    row.forEach((a, j) => (s += a * vector[j]!));
    worst = Math.max(worst, Math.abs(s - value * vector[i]!));
  });
  return worst;
}

/** Compares two unit vectors up to sign. */
function distanceUpToSign(a: ArrayLike<number>, b: ArrayLike<number>): number {
  let plus = 0;
  let minus = 0;
  for (let i = 0; i < a.length; i++) {
    plus = Math.max(plus, Math.abs(a[i]! - b[i]!));
    minus = Math.max(minus, Math.abs(a[i]! + b[i]!));
  }
  return Math.min(plus, minus);
}

const unit = (v: number[]) => {
  const length = Math.hypot(...v);
  return v.map((x) => x / length);
};

describe('realEigenpairs', () => {
  it('the B-spline end matrix A0[t][s] = a_(Mt−s) has eigenvalues 1, 1/M, …, 1/M^(L−1)', () => {
    for (const [m, M] of [[1, 2], [2, 2], [3, 2], [5, 2], [7, 2], [2, 3], [3, 3], [5, 3], [3, 4]] as const) {
      const a = bsplineMask(m, M).coefficients;
      const L = m + 1;
      const A = Array.from({ length: L }, (_, t) => Float64Array.from({ length: L }, (_, s) => a[M * t - s] ?? 0));
      const pairs = realEigenpairs(A);
      pairs.forEach(({ value, vector }, k) => {
        expect(value).toBeCloseTo(M ** -k, 13);
        expect(residual(A, value, vector)).toBeLessThan(1e-14);
      });
    }
  });

  it('the second-difference matrix tridiag(−1, 2, −1) of size 8 has eigenpairs 2 − 2cos(kπ/9), sin(jkπ/9)', () => {
    const n = 8;
    const A = Array.from({ length: n }, (_, i) => Float64Array.from({ length: n }, (_, j) => (i === j ? 2 : Math.abs(i - j) === 1 ? -1 : 0)));
    const pairs = realEigenpairs(A);
    pairs.forEach(({ value, vector }, index) => {
      const k = n - index;
      expect(value).toBeCloseTo(2 - 2 * Math.cos((k * Math.PI) / (n + 1)), 14);
      const exact = unit(Array.from({ length: n }, (_, j) => Math.sin(((j + 1) * k * Math.PI) / (n + 1))));
      expect(distanceUpToSign(vector, exact)).toBeLessThan(1e-13);
    });
  });

  it('S·D·S⁻¹ with S unit upper triangular has the eigenvalues D sorted by |λ| and the columns of S as eigenvectors', () => {
    // S has integer entries and S⁻¹ = I − N + N² − N³ (N strictly upper, N⁴ = 0) is an integer matrix too.
    const S = [[1, 2, -1, 3], [0, 1, 4, -2], [0, 0, 1, 5], [0, 0, 0, 1]];
    const N = S.map((row, i) => row.map((v, j) => (i === j ? 0 : v)));
    const times = (X: number[][], Y: number[][]) => X.map((row) => Y[0]!.map((_, j) => row.reduce((s, v, k) => s + v * Y[k]![j]!, 0)));
    const N2 = times(N, N);
    const N3 = times(N2, N);
    const inverse = S.map((row, i) => row.map((_, j) => (i === j ? 1 : 0) - N[i]![j]! + N2[i]![j]! - N3[i]![j]!));
    expect(times(S, inverse)).toEqual([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]);
    const D = [0.5, -3, 2, -0.25];
    const A = times(times(S, D.map((d, i) => D.map((_, j) => (i === j ? d : 0)))), inverse);
    const pairs = realEigenpairs(matrix(A));
    expect(pairs.map((p) => p.value)).toEqual([-3, 2, 0.5, -0.25].map((v) => expect.closeTo(v, 13)));
    for (const { value, vector } of pairs) {
      const column = D.indexOf(D.find((d) => Math.abs(d - value) < 1e-9)!);
      expect(distanceUpToSign(vector, unit(S.map((row) => row[column]!)))).toBeLessThan(1e-13);
    }
  });

  it('for random symmetric matrices the eigenpairs satisfy A e = λ e, Σ λ = trace and Σ λ² = ‖A‖_F²', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 12 }).chain((n) =>
          fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: n * n, maxLength: n * n }).map((e) => ({ n, e })),
        ),
        ({ n, e }) => {
          const A = Array.from({ length: n }, (_, i) => Float64Array.from({ length: n }, (_, j) => e[Math.min(i, j) * n + Math.max(i, j)]!));
          const pairs = realEigenpairs(A);
          const scale = 1 + Math.max(...A.map((row) => Math.max(...row.map(Math.abs))));
          let trace = 0;
          let frobenius = 0;
          A.forEach((row, i) => {
            trace += row[i]!;
            row.forEach((v) => (frobenius += v * v));
          });
          expect(Math.abs(pairs.reduce((s, p) => s + p.value, 0) - trace)).toBeLessThan(1e-11 * scale * n);
          expect(Math.abs(pairs.reduce((s, p) => s + p.value ** 2, 0) - frobenius)).toBeLessThan(1e-10 * scale ** 2 * n);
          for (let k = 1; k < n; k++) expect(Math.abs(pairs[k - 1]!.value)).toBeGreaterThanOrEqual(Math.abs(pairs[k]!.value));
          for (const { value, vector } of pairs) {
            expect(Math.hypot(...vector)).toBeCloseTo(1, 14);
            expect(residual(A, value, vector)).toBeLessThan(1e-9 * scale);
          }
        },
      ),
    );
  });

  it('for random S·D·S⁻¹ with distinct real D the eigenvalues are D and each pair satisfies A e = λ e', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 1, max: 10 }).chain((n) =>
          fc.record({
            n: fc.constant(n),
            D: fc.uniqueArray(fc.integer({ min: -40, max: 40 }), { minLength: n, maxLength: n }),
            R: fc.array(fc.double({ min: -1, max: 1, noNaN: true }), { minLength: n * n, maxLength: n * n }),
          }),
        ),
        ({ n, D, R }) => {
          const S = Array.from({ length: n }, (_, i) => Float64Array.from({ length: n }, (_, j) => (i === j ? 1 : 0) + (0.3 * R[i * n + j]!) / n));
          const inverseColumns = Array.from({ length: n }, (_, j) => solve(S, Float64Array.from({ length: n }, (_, i) => (i === j ? 1 : 0)))!);
          const A = Array.from({ length: n }, (_, i) =>
            Float64Array.from({ length: n }, (_, j) => D.reduce((s, d, k) => s + S[i]![k]! * (d / 8) * inverseColumns[j]![k]!, 0)),
          );
          const pairs = realEigenpairs(A);
          const ascending = (v: number[]) => [...v].sort((a, b) => a - b);
          const got = ascending(pairs.map((p) => p.value));
          ascending(D.map((d) => d / 8)).forEach((d, k) => expect(Math.abs(got[k]! - d)).toBeLessThan(1e-11));
          for (const { value, vector } of pairs) expect(residual(A, value, vector)).toBeLessThan(1e-12);
        },
      ),
      { numRuns: 300 },
    );
  });

  it('a rotation and a cyclic permutation (complex eigenvalues) give a RangeError', () => {
    expect(() => realEigenpairs(matrix([[0, -1], [1, 0]]))).toThrow(RangeError);
    expect(() => realEigenpairs(matrix([[0, 0, 1], [1, 0, 0], [0, 1, 0]]))).toThrow(/complex eigenvalues/);
    expect(() => realEigenpairs(matrix([[1, 2, 0, 0], [-3, 1, 0, 0], [0, 0, 2, 1], [0, 0, 0, 3]]))).toThrow(RangeError);
  });

  it('non-square, empty, oversized and non-finite matrices give a RangeError naming A', () => {
    expect(() => realEigenpairs(matrix([[1, 2]]))).toThrow(/A must be square/);
    expect(() => realEigenpairs([])).toThrow(/A must be a square matrix of size 1 to 64/);
    expect(() => realEigenpairs(Array.from({ length: 65 }, () => new Float64Array(65)))).toThrow(RangeError);
    expect(() => realEigenpairs(matrix([[1, Number.NaN], [0, 1]]))).toThrow(/finite/);
  });

  it('a 1 × 1 matrix and a diagonal matrix give their entries as eigenvalues', () => {
    expect(realEigenpairs(matrix([[-7]]))).toEqual([{ value: -7, vector: Float64Array.from([1]) }]);
    const pairs = realEigenpairs(matrix([[1, 0, 0], [0, -4, 0], [0, 0, 2]]));
    expect(pairs.map((p) => p.value)).toEqual([-4, 2, 1]);
  });
});

describe('realSchur', () => {
  it('gives A = Q T Qᵀ with Q orthogonal and T upper triangular, |T_kk| descending, also for a Jordan block', () => {
    const jordan = matrix([[0.5, 1, 0, 0], [0, 0.5, 0, 0], [0, 0, 2, 0], [1, 0, 0, -0.25]]);
    const a = bsplineMask(4, 3).coefficients;
    const A0 = Array.from({ length: 5 }, (_, t) => Float64Array.from({ length: 5 }, (_, s) => a[3 * t - s] ?? 0));
    for (const A of [jordan, A0]) {
      const { T, Q } = realSchur(A);
      const n = A.length;
      for (let i = 0; i < n; i++) {
        for (let j = 0; j < n; j++) {
          let qtq = 0;
          let qtqt = 0;
          for (let k = 0; k < n; k++) {
            qtq += Q[k]![i]! * Q[k]![j]!;
            for (let l = 0; l < n; l++) qtqt += Q[i]![k]! * T[k]![l]! * Q[j]![l]!;
          }
          expect(qtq).toBeCloseTo(i === j ? 1 : 0, 14);
          expect(qtqt).toBeCloseTo(A[i]![j]!, 13);
          if (i > j) expect(T[i]![j]).toBe(0);
        }
        if (i > 0) expect(Math.abs(T[i - 1]![i - 1]!)).toBeGreaterThanOrEqual(Math.abs(T[i]![i]!));
      }
    }
  });
});
