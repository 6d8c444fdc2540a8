import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { spectralRadius } from '../../../../src/core/internal/spectralRadius';

const rows = (a: number[][]) => a.map((r) => Float64Array.from(r));

describe('spectralRadius(A)', () => {
  it('finds complex eigenvalues: a rotation by any angle has radius 1, a scaled one its scale', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 2 * Math.PI, noNaN: true }), fc.double({ min: 0.1, max: 10, noNaN: true }), (t, r) => {
        const A = rows([[r * Math.cos(t), -r * Math.sin(t)], [r * Math.sin(t), r * Math.cos(t)]]);
        expect(spectralRadius(A)).toBeCloseTo(r, 12);
      }),
    );
  });

  it('gives the largest |λ| of S·diag·S⁻¹ built from known eigenvalues, a complex pair among them', () => {
    // Block diagonal with eigenvalues 0.9, −1.02, 0.3 ± i (the pair largest), conjugated by a unit lower triangular S (exact inverse).
    const D = rows([[0.9, 0, 0, 0], [0, -1.02, 0, 0], [0, 0, 0.3, 1], [0, 0, -1, 0.3]]);
    const S = rows([[1, 0, 0, 0], [2, 1, 0, 0], [-1, 3, 1, 0], [0.5, -2, 4, 1]]);
    const Sinv = rows([[1, 0, 0, 0], [-2, 1, 0, 0], [7, -3, 1, 0], [-32.5, 14, -4, 1]]);
    const mul = (X: Float64Array[], Y: Float64Array[]) => X.map((r) => Float64Array.from(r, (_, j) => r.reduce((s, v, k) => s + v * Y[k]![j]!, 0)));
    expect(mul(S, Sinv).every((r, i) => r.every((v, j) => v === (i === j ? 1 : 0)))).toBe(true);
    expect(spectralRadius(mul(mul(S, D), Sinv))).toBeCloseTo(Math.hypot(0.3, 1), 12);
  });

  it('is |a| for a 1 × 1 matrix and 0 for a nilpotent one', () => {
    expect(spectralRadius(rows([[-3]]))).toBe(3);
    expect(spectralRadius(rows([[0, 1, 0], [0, 0, 1], [0, 0, 0]]))).toBe(0);
  });
});
