import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bsplineMask, gppMask, pitolliMask } from '../../../src/core/index';
import { binom, bsplineExact, gppExact, pitolliExact, q, toNumber, type Q } from './exact';

function expectClose(actual: Float64Array, exact: readonly Q[], tolerance = 1e-14): void {
  expect(actual.length).toBe(exact.length);
  exact.forEach((e, k) => expect(Math.abs(actual[k]! - toNumber(e))).toBeLessThanOrEqual(tolerance));
}

function sumOf(a: Float64Array): number {
  return a.reduce((s, v) => s + v, 0);
}

function isSymmetric(a: Float64Array, tolerance = 1e-14): boolean {
  return a.every((v, k) => Math.abs(v - a[a.length - 1 - k]!) <= tolerance);
}

describe('bsplineMask(N, M), the B-spline mask (13)', () => {
  it('bsplineMask(2, 2) is Chaikin (11), [1, 3, 3, 1]/4', () => {
    expect(Array.from(bsplineMask(2, 2).coefficients)).toEqual([1 / 4, 3 / 4, 3 / 4, 1 / 4]);
  });

  it('bsplineMask(2, 3) is the ternary rule (17), [1, 3, 6, 7, 6, 3, 1]/9', () => {
    expectClose(bsplineMask(2, 3).coefficients, [1, 3, 6, 7, 6, 3, 1].map((c) => q(c, 9)));
  });

  it('bsplineMask(N, 2) is the dyadic closed form (15), C(N+1, k)/2^N', () => {
    for (let N = 0; N <= 40; N++) {
      const exact = Array.from({ length: N + 2 }, (_, k) => q(binom(N + 1, k), 2n ** BigInt(N)));
      expectClose(bsplineMask(N, 2).coefficients, exact);
    }
  });

  it('bsplineMask(N, 3) is the ternary closed form (16), 3^−N Σ_j C(N+1, j) C(j, k−j)', () => {
    for (let N = 0; N <= 25; N++) {
      const exact = Array.from({ length: 2 * N + 3 }, (_, k) => {
        let s = 0n;
        for (let j = Math.floor((k + 1) / 2); j <= k; j++) s += binom(N + 1, j) * binom(j, k - j);
        return q(s, 3n ** BigInt(N));
      });
      expectClose(bsplineMask(N, 3).coefficients, exact);
    }
  });

  it('bsplineMask(N, M) is M^−N (1 + … + z^(M−1))^(N+1) for many N and M', () => {
    for (let M = 2; M <= 7; M++) {
      for (let N = 0; N <= 12; N++) expectClose(bsplineMask(N, M).coefficients, bsplineExact(N, M));
    }
  });

  it('records the factors (1 + z)^(N+1) its closed form has', () => {
    expect(bsplineMask(3, 2).known).toEqual({ factors: 4 });
  });
});

describe('pitolliMask(h, N, M), the h-family (25)', () => {
  const rationals: [number, number][] = [[1, 2], [1, 4], [3, 4], [0, 1], [1, 1], [3, 2], [-1, 3]];

  it('matches the exact formula for rational h, N = 2 … 8, M = 2, 3', () => {
    for (const [p, r] of rationals) {
      for (const M of [2, 3]) {
        for (let N = 2; N <= 8; N++) expectClose(pitolliMask(p / r, N, M).coefficients, pitolliExact(q(p, r), N, M));
      }
    }
  });

  it('pitolliMask(1, N, M) is the B-spline mask', () => {
    for (const M of [2, 3]) for (let N = 2; N <= 6; N++) expectClose(pitolliMask(1, N, M).coefficients, bsplineExact(N, M));
  });

  it('pitolliMask(0, 2, 2) has zero end coefficients: the box shifted by one', () => {
    expect(Array.from(pitolliMask(0, 2, 2).coefficients)).toEqual([0, 1, 1, 0]);
  });

  it('has length (M−1)(N+1)+1, sums to M and is symmetric for every valid h, N, M', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), fc.integer({ min: 2, max: 20 }), fc.constantFrom(2, 3), (h, N, M) => {
        const a = pitolliMask(h, N, M).coefficients;
        expect(a.length).toBe((M - 1) * (N + 1) + 1);
        expect(Math.abs(sumOf(a) - M)).toBeLessThan(1e-13);
        expect(isSymmetric(a)).toBe(true);
      }),
    );
  });
});

describe('gppMask, the Gori–Pezza–Pitolli masks (16) and (20) of the second paper', () => {
  it('gppMask(3, 4) is [1, 8, 14, 8, 1]/16', () => {
    expectClose(gppMask(3, 4).coefficients, [1, 8, 14, 8, 1].map((c) => q(c, 16)));
  });

  it('gppMask(m, h) matches the exact formula (16) for integer h', () => {
    for (let m = 2; m <= 10; m++) for (let h = m; h <= m + 4; h++) expectClose(gppMask(m, h).coefficients, gppExact(m, h));
  });

  it('gppMask(m, m) and gppMask(m, m, 2) are the B-spline of degree m', () => {
    for (let m = 2; m <= 12; m++) expectClose(gppMask(m, m).coefficients, bsplineExact(m, 2));
    for (let m = 4; m <= 12; m++) expectClose(gppMask(m, m, 2).coefficients, bsplineExact(m, 2));
  });

  it('gppMask(m, h) equals pitolliMask(2^(m−h), m, 2)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 2, max: 15 }), fc.double({ min: 0.01, max: 6, noNaN: true }), (m, offset) => {
        const h = m - 1 + offset;
        const gpp = gppMask(m, h).coefficients;
        const pitolli = pitolliMask(2 ** (m - h), m, 2).coefficients;
        gpp.forEach((v, k) => expect(Math.abs(v - pitolli[k]!)).toBeLessThan(1e-14));
      }),
    );
  });

  it('gppMask(m, h, l) has the symbol (19): 2^−h (1+z)^(m−3) (z⁴ + 2^l z³ + c z² + 2^l z + 1)', () => {
    const [m, h, l] = [5, 7, 2];
    const quartic = [1, 2 ** l, 2 ** (4 - m + h) - 2 - 2 ** (l + 1), 2 ** l, 1];
    let symbol = quartic;
    for (let i = 0; i < m - 3; i++) symbol = [...symbol, 0].map((c, k) => c + (symbol[k - 1] ?? 0));
    const a = gppMask(m, h, l).coefficients;
    symbol.forEach((c, k) => expect(Math.abs(a[k]! - c * 2 ** -h)).toBeLessThan(1e-14));
  });

  it('sums to 2 and is symmetric for every valid (m, h) and (m, h, l)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 4, max: 20 }), fc.double({ min: 0.01, max: 8, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true }), (m, offset, l) => {
        for (const a of [gppMask(m, m - 1 + offset).coefficients, gppMask(m, m - 2 + Math.log2(1 + 2 ** (l - 1)) + offset, l).coefficients]) {
          expect(Math.abs(sumOf(a) - 2)).toBeLessThan(1e-12);
          expect(isSymmetric(a, 1e-13)).toBe(true);
        }
      }),
    );
  });
});
