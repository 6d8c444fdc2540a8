import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { openCurveEPI } from '../../../src/core/openCurveEPI';
import { bsplineMask } from '../../../src/core/masks/bspline';
import { gppMask, pitolliMask } from './provenMasks';
import type { Mask } from '../../../src/core/types';
import { clampedKnots, deBoorPoint } from './deBoor';
import { endError } from './endError';

const masks: [string, Mask][] = [
  ['cubic B-spline', bsplineMask(3, 2)],
  ['gppMask(3, 4)', gppMask(3, 4)],
  ['gppMask(5, 6, 2)', gppMask(5, 6, 2)],
  ['pitolliMask(1/2, 3, 3)', pitolliMask(0.5, 3, 3)],
];
const L = (mask: Mask) => (mask.coefficients.length - 1) / (mask.dilation - 1);

const coordinate = fc.double({ min: -100, max: 100, noNaN: true });
const polygon = (min: number, max: number) =>
  fc.integer({ min, max }).chain((n) => fc.array(coordinate, { minLength: 2 * n, maxLength: 2 * n }).map((v) => Float64Array.from(v)));

describe.each(masks)('openCurveEPI with the %s mask', (_, mask) => {
  it('starts at P_0 and ends at P_(n−1)', () => {
    fc.assert(
      fc.property(polygon(L(mask), L(mask) + 8), fc.integer({ min: 0, max: 3 }), (P, level) => {
        const curve = openCurveEPI(P, mask, level);
        const n = P.length / 2;
        expect(curve.length).toBe(2 * ((n - L(mask) + 1) * mask.dilation ** level + 1));
        for (let d = 0; d < 2; d++) {
          expect(Math.abs(curve[d]! - P[d]!)).toBeLessThan(1e-9);
          expect(Math.abs(curve[curve.length - 2 + d]! - P[2 * (n - 1) + d]!)).toBeLessThan(1e-9);
        }
      }),
      { numRuns: 50 },
    );
  });

  it('is affine invariant: the curve of A·P + t is A·(curve of P) + t', () => {
    fc.assert(
      fc.property(polygon(L(mask), L(mask) + 6), fc.array(fc.double({ min: -3, max: 3, noNaN: true }), { minLength: 6, maxLength: 6 }), (P, [a, b, c, d, tx, ty]) => {
        const map = (x: number, y: number) => [a! * x + b! * y + tx!, c! * x + d! * y + ty!];
        const moved = new Float64Array(P.length);
        for (let i = 0; i < P.length; i += 2) moved.set(map(P[i]!, P[i + 1]!), i);
        const curve = openCurveEPI(P, mask, 2);
        const image = openCurveEPI(moved, mask, 2);
        for (let i = 0; i < curve.length; i += 2) {
          const [x, y] = map(curve[i]!, curve[i + 1]!);
          expect(Math.abs(image[i]! - x!)).toBeLessThan(1e-8);
          expect(Math.abs(image[i + 1]! - y!)).toBeLessThan(1e-8);
        }
      }),
      { numRuns: 30 },
    );
  });

  it('does not modify its input points', () => {
    const P = Float64Array.from({ length: 2 * (L(mask) + 3) }, (_, i) => Math.sin(i) * 10);
    const copy = Float64Array.from(P);
    openCurveEPI(P, mask, 3);
    expect(P).toEqual(copy);
  });
});

describe('openCurveEPI with B-spline masks', () => {
  it('equals the clamped B-spline curve evaluated by de Boor’s algorithm, for degrees 1–5 and dilations 2 and 3', () => {
    for (const M of [2, 3]) {
      for (let m = 1; m <= 5; m++) {
        for (const n of [m + 1, m + 2, m + 7]) {
          const P = Float64Array.from({ length: 2 * n }, (_, i) => ((i * 37) % 11) - 5 + i / 3);
          const level = 3;
          const curve = openCurveEPI(P, bsplineMask(m, M), level);
          const knots = clampedKnots(m, 0, n - m);
          for (let g = 0; g < curve.length / 2; g++) {
            const [x, y] = deBoorPoint(knots, m, P, g / M ** level);
            expect(Math.abs(curve[2 * g]! - x)).toBeLessThan(1e-12);
            expect(Math.abs(curve[2 * g + 1]! - y)).toBeLessThan(1e-12);
          }
        }
      }
    }
  });

  it('with four points and the cubic B-spline is the cubic Bézier curve', () => {
    const P = Float64Array.from([0, 0, 1, 3, 4, 3, 6, -1]);
    const curve = openCurveEPI(P, bsplineMask(3, 2), 3);
    for (let g = 0; g <= 8; g++) {
      const t = g / 8;
      const w = [(1 - t) ** 3, 3 * t * (1 - t) ** 2, 3 * t * t * (1 - t), t ** 3];
      expect(curve[2 * g]).toBeCloseTo(w.reduce((s, v, i) => s + v * P[2 * i]!, 0), 13);
      expect(curve[2 * g + 1]).toBeCloseTo(w.reduce((s, v, i) => s + v * P[2 * i + 1]!, 0), 13);
    }
  });
});

describe('openCurveEPI rejects bad input', () => {
  const mask = gppMask(3, 4);
  it('fewer than L points gives a RangeError naming points', () => {
    expect(() => openCurveEPI(Float64Array.from([0, 0, 1, 1, 2, 0]), mask, 2)).toThrow(/points.*at least 4/);
    expect(() => openCurveEPI(Float64Array.from([0, 0, 1]), mask, 2)).toThrow(/points must hold x, y pairs/);
    expect(() => openCurveEPI(Float64Array.from([0, 0, 1, 1, 2, Number.NaN, 3, 0]), mask, 2)).toThrow(/points must be finite/);
  });

  it('a bad level or one over the cap gives a RangeError', () => {
    const P = Float64Array.from([0, 0, 1, 1, 2, 0, 3, 1]);
    expect(() => openCurveEPI(P, mask, -1)).toThrow(/level/);
    expect(() => openCurveEPI(P, mask, 30)).toThrow(/cap/);
  });
});

describe('openCurveEPI where issue 12 found it failing', () => {
  const polygon = (n: number) => Float64Array.from({ length: 2 * n }, (_, i) => 6 * Math.sin(1.7 * i + 0.3));

  it('refuses the box (N = 0, or h = 0 with N = 2, M = 2), whose curve cannot run through both end points', () => {
    for (const mask of [bsplineMask(0, 2), bsplineMask(0, 3), pitolliMask(0, 2, 2)]) {
      expect(() => openCurveEPI(Float64Array.of(2, 4, 6, 4, 6, 8), mask, 1)).toThrow(/box.*free ends/);
    }
  });

  it('is the clamped B-spline of degree N to 1e-12 of the coordinates for B-splines up to N = 20, with no false "not totally positive"', () => {
    for (const M of [2, 3]) {
      for (const m of [9, 12, 15, 20]) {
        for (const n of [m + 1, m + 4, 2 * m + 6]) {
          const P = polygon(n);
          const curve = openCurveEPI(P, bsplineMask(m, M), 2);
          const knots = clampedKnots(m, 0, n - m);
          for (let g = 0; g < curve.length / 2; g++) {
            const [x, y] = deBoorPoint(knots, m, P, g / M ** 2);
            expect(Math.hypot(curve[2 * g]! - x, curve[2 * g + 1]! - y) / 6).toBeLessThan(1e-12);
          }
        }
      }
    }
  });

  it('at h = 0 is the clamped B-spline of the lower degree that φ is (N − 2 for M = 2, N − 1 for M = 3)', () => {
    for (const [N, M] of [[3, 2], [5, 2], [8, 2], [2, 3], [4, 3], [7, 3]] as const) {
      const m = M === 2 ? N - 2 : N - 1;
      const P = polygon(m + 5);
      const curve = openCurveEPI(P, pitolliMask(0, N, M), 2);
      const knots = clampedKnots(m, 0, 5);
      expect(curve.length).toBe(2 * (5 * M ** 2 + 1));
      for (let g = 0; g < curve.length / 2; g++) {
        const [x, y] = deBoorPoint(knots, m, P, g / M ** 2);
        expect(Math.hypot(curve[2 * g]! - x, curve[2 * g + 1]! - y) / 6).toBeLessThan(1e-12);
      }
    }
  });

  it('ends within 1e-12 of P_0 and P_(n−1) for Pitolli and GPP masks up to N = 12, short polygons included', () => {
    const masks = [pitolliMask(0.5, 12, 2), pitolliMask(0.99, 12, 3), pitolliMask(1.5, 12, 2), gppMask(10, 9.01), gppMask(10, 15, 6), pitolliMask(0.25, 9, 3)];
    for (const mask of masks) {
      const L = (mask.coefficients.length - 1) / (mask.dilation - 1);
      for (const n of [L, L + 1, L + 3, 2 * L + 5]) {
        const P = polygon(n);
        expect(endError(P, openCurveEPI(P, mask, 3))).toBeLessThan(1e-12);
      }
    }
  });

  it('near the ends too: a constant polygon gives a constant curve to 1e-14 for Pitolli and GPP masks up to N = 12', () => {
    // Σ b_i = 1 (§3). Before, the scales of Cᵀd = 1 left errors up to 1.3e-5 beside the ends at h = 0.01, N = 12.
    for (const mask of [pitolliMask(0.01, 12, 2), pitolliMask(0.5, 12, 3), gppMask(10, 15, 6), gppMask(10, 9.01), pitolliMask(1.5, 12, 2)]) {
      const L = (mask.coefficients.length - 1) / (mask.dilation - 1);
      for (const n of [L, L + 3]) {
        const curve = openCurveEPI(new Float64Array(2 * n).fill(3.7), mask, 3);
        for (const v of curve) expect(Math.abs(v - 3.7)).toBeLessThan(1e-14 * 3.7);
      }
    }
  });

  it('tends to the clamped B-spline as h → 1: within 5e-11 + (1 − h)/10 of the coordinates at N = 12', () => {
    for (const M of [2, 3]) {
      for (const h of [1 - 1e-6, 1 - 1e-10]) {
        const P = polygon(17);
        const near = openCurveEPI(P, pitolliMask(h, 12, M), 2);
        const bspline = openCurveEPI(P, bsplineMask(12, M), 2);
        const gap = Math.max(...near.map((v, i) => Math.abs(v - bspline[i]!))) / 6;
        expect(gap).toBeLessThan(1e-10 * 0.5 + 0.1 * (1 - h));
      }
    }
  });

  it('says which hypothesis a mask lacks instead of computing nonsense: total positivity, a whole support', () => {
    const fourPoint: Mask = { coefficients: Float64Array.from([-1, 0, 9, 16, 9, 0, -1], (v) => v / 16), dilation: 2 };
    expect(() => openCurveEPI(polygon(8), fourPoint, 2)).toThrow(/totally positive.*no theorem covers this mask.*free ends/);
    expect(() => openCurveEPI(polygon(8), pitolliMask(1.4, 3, 3), 2)).toThrow(/totally positive.*h = 1\.4 is outside \[0, 1\]/);
    const ragged: Mask = { coefficients: Float64Array.from([1, 1, 1, 1], (v) => v / 2), dilation: 3 };
    expect(() => openCurveEPI(polygon(8), ragged, 2)).toThrow(RangeError);
  });
});
