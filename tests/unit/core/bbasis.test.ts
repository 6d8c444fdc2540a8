import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { bBasisMatrix, blendingBBasis } from '../../../src/core/bbasis';
import { bsplineMask } from '../../../src/core/masks/bspline';
import { gppMask } from '../../../src/core/masks/gpp';
import { pitolliMask } from '../../../src/core/masks/pitolli';
import { refinableValues } from '../../../src/core/refinable';
import type { Mask } from '../../../src/core/types';
import { bsplineBasis, clampedKnots } from './deBoor';

const L = (mask: Mask) => (mask.coefficients.length - 1) / (mask.dilation - 1);

/** The start basis u_j(x) = φ(x − (α−L+1) − j) at x = α + g/M^level, read off refinableValues. */
function startBasis(mask: Mask, alpha: number, beta: number, level: number): Float64Array[] {
  const phi = refinableValues(mask, level);
  const grow = mask.dilation ** level;
  const n = beta - alpha + L(mask) - 1;
  const count = (beta - alpha) * grow + 1;
  return Array.from({ length: n }, (_, j) =>
    Float64Array.from({ length: count }, (_, g) => {
      const t = L(mask) - 1 - j + g / grow;
      return t < 0 || t > L(mask) ? 0 : phi.y[Math.round(t * grow)]!;
    }),
  );
}

/** b_i(α + y) (or b_i(β − y)) at y = M^−J, from the start functions at level J and the matrix C. */
function nearEnd(mask: Mask, C: Float64Array[], alpha: number, beta: number, J: number, end: 'alpha' | 'beta'): number[] {
  const u = startBasis(mask, alpha, beta, J);
  const g = end === 'alpha' ? 1 : u[0]!.length - 2;
  return C.map((row) => row.reduce((s, c, j) => s + c * u[j]![g]!, 0));
}

/** min over the grid of f/h where h is clearly positive. */
function gridMinRatio(f: Float64Array, h: Float64Array): number {
  let min = Infinity;
  h.forEach((v, g) => {
    if (v > 1e-6) min = Math.min(min, f[g]! / v);
  });
  return min;
}

const shapeCases: [string, Mask, number, number, number][] = [
  ['φ_{3,4} = gppMask(3, 4) on [0, 4] (Fig. 1)', gppMask(3, 4), 0, 4, 5],
  ['φ_{5,6,2} = gppMask(5, 6, 2) on [0, 6] (Fig. 2)', gppMask(5, 6, 2), 0, 6, 5],
  ['gppMask(3, 4) on the short interval [0, 1]', gppMask(3, 4), 0, 1, 6],
  ['pitolliMask(1/2, 3, 2) on [0, 5]', pitolliMask(0.5, 3, 2), 0, 5, 5],
  ['pitolliMask(1/2, 3, 3) on [−1, 3]', pitolliMask(0.5, 3, 3), -1, 3, 3],
  ['pitolliMask(1/4, 4, 3) on [0, 2]', pitolliMask(0.25, 4, 3), 0, 2, 3],
  ['pitolliMask(3/2, 4, 2) on [2, 9]', pitolliMask(1.5, 4, 2), 2, 9, 4],
];

describe('blendingBBasis with B-spline masks', () => {
  it('equals the clamped B-spline basis (de Boor) for degrees 1–5, dilations 2 and 3 and several intervals', () => {
    for (const M of [2, 3]) {
      for (let m = 1; m <= 5; m++) {
        for (const [alpha, beta] of [[0, 1], [0, 2], [-2, 3], [1, 9], [0, 13]] as const) {
          const level = M === 2 ? 3 : 2;
          const { x, basis } = blendingBBasis(bsplineMask(m, M), alpha, beta, level);
          const knots = clampedKnots(m, alpha, beta);
          expect(basis.length).toBe(beta - alpha + m);
          x.forEach((xg, g) => {
            expect(xg).toBe(alpha + g / M ** level);
            bsplineBasis(knots, m, xg).forEach((expected, i) => expect(Math.abs(basis[i]![g]! - expected)).toBeLessThan(1e-12));
          });
        }
      }
    }
  });

  it('on [0, 1] with m = 3 is the Bernstein basis C(3, i) x^i (1 − x)^(3−i)', () => {
    for (const M of [2, 3]) {
      const { x, basis } = blendingBBasis(bsplineMask(3, M), 0, 1, 4);
      const binomials = [1, 3, 3, 1];
      x.forEach((xg, g) => binomials.forEach((c, i) => expect(basis[i]![g]!).toBeCloseTo(c * xg ** i * (1 - xg) ** (3 - i), 14)));
    }
  });

  it('C for the cubic B-spline on [0, 4] is the identity except for the rows of the first and last three functions', () => {
    const C = bBasisMatrix(bsplineMask(3, 2), 0, 4);
    expect(C.length).toBe(7);
    expect(Array.from(C[3]!)).toEqual([0, 0, 0, 1, 0, 0, 0]);
    // b_0 = 6·u_0: the clamped b_0 = (1 − x)^3 on [0, 1] and u_0 = φ(x + 3) = (1 − x)^3/6.
    expect(C[0]![0]).toBeCloseTo(6, 12);
  });
});

describe.each(shapeCases)('blendingBBasis for %s', (_, mask, alpha, beta, level) => {
  const { x, basis, C } = blendingBBasis(mask, alpha, beta, level);
  const n = basis.length;
  const u = startBasis(mask, alpha, beta, level);

  it('has n = β − α + L − 1 functions on the grid α + i/M^level', () => {
    expect(n).toBe(beta - alpha + L(mask) - 1);
    expect(x.length).toBe((beta - alpha) * mask.dilation ** level + 1);
    expect(x[0]).toBe(alpha);
    expect(x[x.length - 1]).toBeCloseTo(beta, 14);
  });

  it('is a partition of unity and non-negative', () => {
    x.forEach((_, g) => {
      let sum = 0;
      for (const b of basis) {
        expect(b[g]!).toBeGreaterThan(-1e-12);
        sum += b[g]!;
      }
      expect(sum).toBeCloseTo(1, 12);
    });
  });

  it('interpolates at the ends: b_0(α) = 1, b_(n−1)(β) = 1 and every other function is 0 there', () => {
    const last = x.length - 1;
    basis.forEach((b, i) => {
      expect(b[0]!).toBeCloseTo(i === 0 ? 1 : 0, 12);
      expect(b[last]!).toBeCloseTo(i === n - 1 ? 1 : 0, 12);
    });
  });

  it('C·u reproduces the sampled basis, with u from refinableValues', () => {
    basis.forEach((b, i) => b.forEach((v, g) => expect(C[i]!.reduce((s, c, j) => s + c * u[j]![g]!, 0)).toBeCloseTo(v, 12)));
  });

  it('satisfies Proposition A: inf b_i/b_j = 0 for i ≠ j (on the grid, or as a geometric decay at an end)', () => {
    for (let i = 0; i < n; i++) {
      for (let j = 0; j < n; j++) {
        if (i === j || gridMinRatio(basis[i]!, basis[j]!) <= 1e-9) continue;
        // Both vanish at an end: b_i/b_j at y = M^−J must fall by a fixed factor per level, so its limit is 0.
        const end = Math.abs(basis[i]![0]!) < 1e-12 && Math.abs(basis[j]![0]!) < 1e-12 && i > j ? 'alpha' : 'beta';
        const ratios = [2, 3, 4, 5].map((J) => {
          const b = nearEnd(mask, C, alpha, beta, J, end);
          return b[i]! / b[j]!;
        });
        for (let k = 1; k < ratios.length; k++) expect(ratios[k]!).toBeLessThan(0.95 * ratios[k - 1]!);
      }
    }
  });

  it('the start basis u is not a B-basis: inf u_1/u_0 > 0 violates Proposition A', () => {
    expect(gridMinRatio(u[1]!, u[0]!)).toBeGreaterThan(0.1);
  });
});

describe('blendingBBasis invariants', () => {
  it('for random GPP (m, h) masks and intervals the basis sums to 1, is ≥ 0 and interpolates at both ends', () => {
    fc.assert(
      fc.property(
        fc.integer({ min: 2, max: 6 }),
        fc.double({ min: 0.05, max: 3, noNaN: true }),
        fc.integer({ min: -5, max: 5 }),
        fc.integer({ min: 1, max: 9 }),
        (m, excess, alpha, length) => {
          const { basis } = blendingBBasis(gppMask(m, m - 1 + excess), alpha, alpha + length, 3);
          const last = basis[0]!.length - 1;
          for (let g = 0; g <= last; g++) {
            expect(basis.reduce((s, b) => s + b[g]!, 0)).toBeCloseTo(1, 10);
            for (const b of basis) expect(b[g]!).toBeGreaterThan(-1e-10);
          }
          expect(basis[0]![0]).toBeCloseTo(1, 10);
          expect(basis[basis.length - 1]![last]).toBeCloseTo(1, 10);
        },
      ),
      { numRuns: 60 },
    );
  });

  it('depends on [α, β] only through β − α: C on [α, β] equals C on [α + 7, β + 7]', () => {
    const mask = gppMask(4, 4.5);
    expect(bBasisMatrix(mask, -3, 5)).toEqual(bBasisMatrix(mask, 4, 12));
  });

  it('a symmetric mask gives a centrally symmetric basis: b_i(x) = b_(n−1−i)(α + β − x)', () => {
    const { basis } = blendingBBasis(gppMask(5, 6, 2), 0, 6, 4);
    const last = basis[0]!.length - 1;
    basis.forEach((b, i) => b.forEach((v, g) => expect(v).toBeCloseTo(basis[basis.length - 1 - i]![last - g]!, 11)));
  });
});

describe('blendingBBasis and bBasisMatrix reject bad input', () => {
  const mask = bsplineMask(3, 2);
  it('α ≥ β or non-integer α, β give a RangeError naming alpha and beta', () => {
    expect(() => blendingBBasis(mask, 2, 2, 3)).toThrow(/alpha and beta must satisfy alpha < beta/);
    expect(() => bBasisMatrix(mask, 3, 1)).toThrow(RangeError);
    expect(() => blendingBBasis(mask, 0.5, 2, 3)).toThrow(/alpha must be an integer/);
    expect(() => bBasisMatrix(mask, 0, Number.NaN)).toThrow(/beta must be an integer/);
    expect(() => bBasisMatrix(mask, 0, Infinity)).toThrow(/beta must be an integer/);
  });

  it('a negative or fractional level gives a RangeError naming level', () => {
    expect(() => blendingBBasis(mask, 0, 2, -1)).toThrow(/level/);
    expect(() => blendingBBasis(mask, 0, 2, 1.5)).toThrow(/level/);
  });

  it('more than 2^22 output values give a RangeError about the cap', () => {
    expect(() => blendingBBasis(mask, 0, 100, 16)).toThrow(/cap of 4194304/);
    expect(() => bBasisMatrix(mask, 0, 3000)).toThrow(/cap of 4194304/);
  });

  it('masks without a B-basis give a RangeError: zero end coefficients, too long a support, no total positivity', () => {
    expect(() => bBasisMatrix(pitolliMask(0, 3, 2), 0, 4)).toThrow(/a_0 and a_K must be nonzero/);
    expect(() => bBasisMatrix(bsplineMask(45, 2), 0, 4)).toThrow(/support L must be at most 40/);
    expect(() => bBasisMatrix(pitolliMask(3, 3, 2), 0, 4)).toThrow(/not totally positive/);
    // A mask without a family must bring a theorem: a negative coefficient leaves none.
    const complexEnd = { coefficients: Float64Array.from([-0.25, 0.5, 0.75, 0.75, 0.5, -0.25]), dilation: 2 };
    expect(() => bBasisMatrix(complexEnd, 0, 4)).toThrow(/needs a totally positive φ, and no theorem covers this mask/);
  });
});
