import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bsplineMask, maskInfo, type Mask, type MaskInfo } from '../../../src/core/index';
import { gppScheme, gppVerdict, makeMask, pitolliScheme } from '../../../src/schemes/index';
import { polynomialRoots } from '../../../src/core/internal/roots';

type C = [number, number];
// The families' masks as the app makes them: with the papers' total-positivity theorems attached (src/schemes).
const pitolliMask = (h: number, N: number, M: number): Mask => makeMask(pitolliScheme(h, N, M));
const gppMask = (m: number, h: number, l?: number): Mask => makeMask(gppScheme(m, h, l));
const times = ([a, b]: C, [c, d]: C): C => [a * c - b * d, a * d + b * c];

/** Multiplies polynomials with complex coefficients. */
function multiply(p: C[], r: C[]): C[] {
  const out: C[] = Array.from({ length: p.length + r.length - 1 }, () => [0, 0]);
  p.forEach((pi, i) => r.forEach((rj, j) => {
    const [x, y] = times(pi, rj);
    out[i + j] = [out[i + j]![0] + x, out[i + j]![1] + y];
  }));
  return out;
}

/**
 * Checks the invariants every fixture must satisfy: sum = M, symmetry, L = K/(M−1), and that
 * box^factors · q and box^factors · lead · Π (z − root) both give back the symbol.
 */
function validate(mask: Mask, info: MaskInfo): void {
  const a = Array.from(mask.coefficients);
  const M = mask.dilation;
  const scale = Math.max(...a.map(Math.abs));
  expect(info.sum).toBeCloseTo(M, 12);
  expect(info.symmetric).toBe(a.every((v, k) => Math.abs(v - a[a.length - 1 - k]!) < 1e-13));
  const first = a.findIndex((v) => v !== 0);
  const last = a.length - 1 - [...a].reverse().findIndex((v) => v !== 0);
  expect(info.support).toEqual([first / (M - 1), last / (M - 1)]);
  expect(info.supportLength).toBe(Math.ceil((a.length - 1) / (M - 1)));
  expect(info.positive).toBe(a.every((v) => v > 0));
  expect(info.polynomialDegree).toBe(info.factors - 1);
  let box: C[] = [[1, 0]];
  for (let c = 0; c < info.factors; c++) box = multiply(box, Array.from({ length: M }, () => [1, 0] as C));
  const fromRemainder = multiply(box, Array.from(info.remainder, (v) => [v, 0] as C));
  const lead = [...a].reverse().find((v) => v !== 0)!;
  const fromRoots = info.roots.reduce((p, z) => multiply(p, [[-z.re, -z.im], [1, 0]]), multiply(box, [[lead, 0]]));
  // Zero leading coefficients (h = 0) drop out of the product of the roots. Multiplying out many roots
  // is itself ill conditioned, so long remainders are checked root by root instead (backward error).
  if (info.roots.length > 12) {
    info.roots.forEach((z) => {
      const [value, bound] = Array.from(info.remainder).reduceRight<[C, number]>(
        ([v, b], c) => [[v[0] * z.re - v[1] * z.im + c, v[0] * z.im + v[1] * z.re], b * Math.hypot(z.re, z.im) + Math.abs(c)],
        [[0, 0], 0],
      );
      expect(Math.hypot(...value)).toBeLessThan(1e-12 * bound);
    });
  }
  const checks = info.roots.length > 12 ? [fromRemainder] : [fromRemainder, fromRoots];
  for (const product of checks) {
    expect(product.length).toBeLessThanOrEqual(a.length);
    a.forEach((ak, k) => {
      const [re, im] = product[k] ?? [0, 0];
      expect(Math.abs(re - ak)).toBeLessThan(1e-12 * scale);
      expect(Math.abs(im)).toBeLessThan(1e-12 * scale);
    });
  }
}

interface Expected {
  factors: number;
  smoothness: number;
  shapePreserving: boolean;
  support: [number, number];
  proven: boolean;
}

const fixtures: [string, Mask, Expected][] = [
  ['box B_0', bsplineMask(0, 2), { factors: 1, smoothness: -1, shapePreserving: false, support: [0, 1], proven: true }],
  ['Chaikin', bsplineMask(2, 2), { factors: 3, smoothness: 1, shapePreserving: true, support: [0, 3], proven: true }],
  ['cubic B-spline', bsplineMask(3, 2), { factors: 4, smoothness: 2, shapePreserving: true, support: [0, 4], proven: true }],
  ['ternary (17)', bsplineMask(2, 3), { factors: 3, smoothness: 1, shapePreserving: true, support: [0, 3], proven: true }],
  ['φ_{h,2,2}, h = 0.5', pitolliMask(0.5, 2, 2), { factors: 1, smoothness: 0, shapePreserving: false, support: [0, 3], proven: true }],
  ['φ_{h,2,3}, h = 0.5', pitolliMask(0.5, 2, 3), { factors: 2, smoothness: 1, shapePreserving: true, support: [0, 3], proven: true }],
  ['φ_{h,2,2}, h = 0 (shifted box)', pitolliMask(0, 2, 2), { factors: 1, smoothness: -1, shapePreserving: false, support: [1, 2], proven: true }],
  ['φ_{h,4,2}, h = 0 (shifted quadratic)', pitolliMask(0, 4, 2), { factors: 3, smoothness: 1, shapePreserving: true, support: [1, 4], proven: true }],
  ['φ_{h,2,3}, h = 1.4', pitolliMask(1.4, 2, 3), { factors: 2, smoothness: 1, shapePreserving: false, support: [0, 3], proven: false }],
  ['φ_{h,3,2}, h = 1.5', pitolliMask(1.5, 3, 2), { factors: 2, smoothness: 1, shapePreserving: true, support: [0, 4], proven: true }],
  ['φ_{h,3,2}, h = 2.5', pitolliMask(2.5, 3, 2), { factors: 2, smoothness: 1, shapePreserving: false, support: [0, 4], proven: false }],
  ['GPP (3, 4)', gppMask(3, 4), { factors: 2, smoothness: 1, shapePreserving: true, support: [0, 4], proven: true }],
  ['GPP (6, 5.5)', gppMask(6, 5.5), { factors: 5, smoothness: 4, shapePreserving: true, support: [0, 7], proven: true }],
  ['GPP (5, 7, 2)', gppMask(5, 7, 2), { factors: 2, smoothness: 1, shapePreserving: true, support: [0, 6], proven: true }],
  ['GPP (7, 9, 1)', gppMask(7, 9, 1), { factors: 4, smoothness: 3, shapePreserving: true, support: [0, 8], proven: true }],
  ['φ_{h,3,3}, h = 1 (cubic B-spline)', pitolliMask(1, 3, 3), { factors: 4, smoothness: 2, shapePreserving: true, support: [0, 4], proven: true }],
  ['GPP (4, 4) (quartic B-spline)', gppMask(4, 4), { factors: 5, smoothness: 3, shapePreserving: true, support: [0, 5], proven: true }],
  ['GPP (5, 5, 2) (quintic B-spline)', gppMask(5, 5, 2), { factors: 6, smoothness: 4, shapePreserving: true, support: [0, 6], proven: true }],
  ['GPP (5, 6, 3), h = m + l − 2', gppMask(5, 6, 3), { factors: 4, smoothness: 3, shapePreserving: true, support: [0, 6], proven: true }],
];

describe('maskInfo(mask)', () => {
  it.each(fixtures)('%s: factors, smoothness, shape preservation, support and TP verdict', (_, mask, expected) => {
    const info = maskInfo(mask);
    validate(mask, info);
    expect({
      factors: info.factors,
      smoothness: info.smoothness,
      shapePreserving: info.shapePreserving,
      support: info.support,
      proven: info.totalPositivity.proven,
    }).toEqual(expected);
    expect(info.shapePreserving).toBe(info.reproductionDegree === 1 && info.totalPositivity.proven);
    expect(info.totalPositivity.reason.length).toBeGreaterThan(10);
  });

  it('predicts C^(N−1) with N+1 factors for the B-spline of degree N, any M', () => {
    for (let M = 2; M <= 5; M++) {
      for (let N = 0; N <= 40; N += M) {
        const info = maskInfo(bsplineMask(N, M));
        expect([info.factors, info.smoothness, info.remainder.length, info.roots.length]).toEqual([N + 1, Math.max(-1, N - 1), 1, 0]);
      }
    }
  });

  it('predicts C^(N+M−4) with support N+1 for the Pitolli family with 0 < h < 1', () => {
    fc.assert(
      fc.property(fc.double({ min: 0.01, max: 0.99, noNaN: true }), fc.integer({ min: 2, max: 30 }), fc.constantFrom(2, 3), (h, N, M) => {
        const mask = pitolliMask(h, N, M);
        const info = maskInfo(mask);
        validate(mask, info);
        expect([info.factors, info.smoothness, info.support]).toEqual([M === 2 ? N - 1 : N, N + M - 4, [0, N + 1]]);
        expect(info.shapePreserving).toBe(N >= 5 - M);
        expect(info.totalPositivity.proven).toBe(true);
      }),
      { numRuns: 60 },
    );
  });

  it('predicts C^(m−2) for GPP (m, h) and C^(m−4) for GPP (m, h, l)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 4, max: 25 }), fc.double({ min: 0.05, max: 4, noNaN: true }), fc.double({ min: -2, max: 3, noNaN: true }), (m, offset, l) => {
        const h = m - 1 + offset;
        fc.pre(Math.abs(h - m) > 1e-6);
        expect(maskInfo(gppMask(m, h)).smoothness).toBe(m - 2);
        const h4 = m - 2 + Math.log2(1 + 2 ** (l - 1)) + offset;
        fc.pre(Math.abs(h4 - (m + l - 2)) > 1e-3);
        const info = maskInfo(gppMask(m, h4, l));
        expect(info.smoothness).toBe(m - 4);
        expect(info.totalPositivity.proven).toBe(true);
      }),
      { numRuns: 60 },
    );
  });

  it('finds the roots −3 ± 2√2 of q for φ_{h,2,2}, h = 1/2 (q ∝ z² + 6z + 1)', () => {
    const roots = maskInfo(pitolliMask(0.5, 2, 2)).roots.map((z) => z.re).sort((x, y) => x - y);
    expect(roots[0]).toBeCloseTo(-3 - 2 * Math.SQRT2, 13);
    expect(roots[1]).toBeCloseTo(-3 + 2 * Math.SQRT2, 13);
  });

  it('names the proven range when total positivity is not proven', () => {
    expect(maskInfo(pitolliMask(1.4, 2, 3)).totalPositivity.reason).toContain('h = 1.4 is outside [0, 1], the range the first paper proves for M = 3');
    expect(maskInfo(pitolliMask(2.5, 3, 2)).totalPositivity.reason).toContain('outside [0, 2)');
    expect(maskInfo(pitolliMask(-0.5, 3, 3)).totalPositivity.proven).toBe(false);
    expect(gppVerdict(gppScheme(5, 4, 2))).toMatchObject({ proven: false });
    expect(gppVerdict(gppScheme(5, 4, 2)).reason).toContain('h > m − 2 + log2(1 + 2^(l−1))');
  });

  it('without a known verdict proves TP for B-spline symbols, and else only for M = 2 with a Hurwitz symbol and a symmetric, positive mask', () => {
    const bare = (m: Mask): Mask => ({ coefficients: m.coefficients, dilation: m.dilation });
    expect(maskInfo(bare(bsplineMask(3, 2))).totalPositivity.proven).toBe(true);
    expect(maskInfo(bare(gppMask(4, 3.5))).totalPositivity.proven).toBe(true);
    expect(maskInfo(bare(pitolliMask(2.5, 3, 2))).totalPositivity.proven).toBe(false);
    // A bare B-spline mask is recognised by its symbol, for any M; another ternary mask has no theorem.
    expect(maskInfo(bare(bsplineMask(2, 3))).totalPositivity).toMatchObject({ proven: true, reason: expect.stringContaining('B-spline') });
    expect(maskInfo(bare(pitolliMask(0, 3, 2))).totalPositivity.proven).toBe(true);
    expect(maskInfo(bare(pitolliMask(0.5, 3, 2))).totalPositivity.proven).toBe(true);
    const ternary = maskInfo(bare(pitolliMask(0.5, 2, 3))).totalPositivity;
    expect(ternary).toMatchObject({ proven: false });
    expect(ternary.reason).toContain('no theorem covers this mask');
    const skew = maskInfo({ coefficients: Float64Array.from([0.25, 0.5, 0.75, 0.5]), dilation: 2 });
    expect([skew.symmetric, skew.totalPositivity.proven, skew.reproductionDegree]).toEqual([false, false, 0]);
  });

  it('without a source counts the same factors numerically as the family formula, for moderate degrees', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1.9, noNaN: true }), fc.integer({ min: 2, max: 10 }), fc.constantFrom(2, 3), (h, N, M) => {
        const mask = pitolliMask(h, N, M);
        fc.pre(Math.abs(h - 1) > 1e-6);
        const bare = maskInfo({ coefficients: mask.coefficients, dilation: M });
        expect([bare.factors, bare.smoothness]).toEqual([maskInfo(mask).factors, maskInfo(mask).smoothness]);
      }),
      { numRuns: 60 },
    );
  });

  it('factors a degree-80 symbol without a source and finds its 78 remaining roots', () => {
    // (1 + z)² (z^78 + 1)/4: the remaining roots are the 78 roots of −1, all on the unit circle.
    const q = new Float64Array(79);
    q[0] = q[78] = 0.25;
    const a = new Float64Array(81).map((_, k) => (q[k] ?? 0) + 2 * (q[k - 1] ?? 0) + (q[k - 2] ?? 0));
    const mask: Mask = { coefficients: a, dilation: 2 };
    const info = maskInfo(mask);
    validate(mask, info);
    expect(info.factors).toBe(2);
    expect(info.roots.length).toBe(78);
    info.roots.forEach((z) => {
      expect(Math.hypot(z.re, z.im)).toBeCloseTo(1, 10);
      expect(Math.abs(Math.cos(78 * Math.atan2(z.im, z.re)) + 1)).toBeLessThan(1e-9);
    });
    expect(info.totalPositivity.proven).toBe(false);
  });
});

describe('polynomialRoots(p)', () => {
  it('finds the 80th roots of unity from z^80 − 1', () => {
    const p = new Float64Array(81);
    p[0] = -1;
    p[80] = 1;
    const angles = polynomialRoots(p).map((z) => {
      expect(Math.hypot(z.re, z.im)).toBeCloseTo(1, 13);
      return Math.round((Math.atan2(z.im, z.re) / (2 * Math.PI)) * 80 + 80) % 80;
    });
    expect(new Set(angles).size).toBe(80);
  });

  it('recovers well-separated real roots and conjugate pairs it was built from', () => {
    const root = fc.tuple(fc.double({ min: 0.3, max: 2, noNaN: true }), fc.double({ min: 0, max: Math.PI, noNaN: true }));
    fc.assert(
      fc.property(fc.uniqueArray(root, { minLength: 1, maxLength: 8, comparator: (x, y) => Math.hypot(x[0] - y[0], x[1] - y[1]) < 0.3 }), (polar) => {
        const roots = polar.flatMap(([r, t]): C[] => (t < 0.2 ? [[-r, 0]] : [[r * Math.cos(t), r * Math.sin(t)], [r * Math.cos(t), -r * Math.sin(t)]]));
        fc.pre(roots.every((z, i) => roots.every((w, j) => i === j || Math.hypot(z[0] - w[0], z[1] - w[1]) > 0.1)));
        const p = roots.reduce<C[]>((poly, [re, im]) => multiply(poly, [[-re, -im], [1, 0]]), [[1, 0]]).map(([re]) => re);
        const found = polynomialRoots(p);
        expect(found.length).toBe(roots.length);
        for (const [re, im] of roots) {
          expect(Math.min(...found.map((z) => Math.hypot(z.re - re, z.im - im)))).toBeLessThan(1e-7);
        }
      }),
      { numRuns: 60 },
    );
  });

  it('gives j exact zeros for a factor z^j, and refuses the zero polynomial', () => {
    expect(polynomialRoots([0, 0, 2, 1])).toEqual([{ re: 0, im: 0 }, { re: 0, im: 0 }, { re: -2, im: 0 }]);
    expect(() => polynomialRoots([0, 0])).toThrow(RangeError);
  });
});
