import { describe, expect, it } from 'vitest';
import { bsplineMask, curvePoints, fitControlPolygon, gppMask, limitPoints, pitolliMask, polylineDistance, type Mask } from '../../../../src/core/index';
import { curveBasis } from '../../../../src/core/fit/basis';

const maxDiff = (a: Float64Array, b: Float64Array) => a.reduce((m, v, i) => Math.max(m, Math.abs(v - b[i]!)), 0);

/** A wobbly closed polygon: a star-ish shape of n points. */
function polygon(n: number): Float64Array {
  const out = new Float64Array(2 * n);
  for (let j = 0; j < n; j++) {
    const t = (2 * Math.PI * j) / n;
    const r = 1 + 0.25 * Math.cos(3 * t);
    out[2 * j] = r * Math.cos(t);
    out[2 * j + 1] = r * Math.sin(t);
  }
  return out;
}

/** The circle of radius r, sampled at k points. */
function circle(k: number, r = 1): Float64Array {
  return Float64Array.from({ length: 2 * k }, (_, i) => r * (i % 2 === 0 ? Math.cos : Math.sin)((2 * Math.PI * Math.floor(i / 2)) / k));
}

describe('curveBasis', () => {
  it('is the cubic B-spline at the integers (1/6, 4/6, 1/6) for bsplineMask(3, 2), closed', () => {
    const n = 6;
    const basis = curveBasis(n, bsplineMask(3, 2), 0, { closed: true });
    expect(basis.rows).toBe(n);
    for (let r = 0; r < n; r++) {
      const expected = new Float64Array(n);
      // γ(r) = Σ P_k φ(r − k), φ(1) = φ(3) = 1/6, φ(2) = 2/3.
      expected[(r - 1 + n) % n] = 1 / 6;
      expected[(r - 2 + n) % n] = 4 / 6;
      expected[(r - 3 + n) % n] = 1 / 6;
      expect(maxDiff(basis.values.slice(r * n, r * n + n), expected)).toBeLessThan(1e-14);
    }
  });
});

describe('fitControlPolygon', () => {
  const masks: [string, Mask][] = [
    ['cubic B-spline', bsplineMask(3, 2)],
    ['Pitolli h = 0.3, N = 2, M = 3', pitolliMask(0.3, 2, 3)],
    ['GPP m = 4, h = 3.5', gppMask(4, 3.5)],
  ];

  for (const [name, mask] of masks) {
    it(`recovers the polygon of a ${name} limit curve, closed and open, from its points at their parameters`, () => {
      const P = polygon(9);
      const closed = limitPoints(P, mask, 4, { closed: true });
      const count = closed.length / 2;
      const fit = fitControlPolygon(closed, 9, mask, { closed: true, iterations: 0, parameters: Float64Array.from({ length: count }, (_, i) => i / count) });
      expect(maxDiff(fit.points, P)).toBeLessThan(1e-6);
      // The target's own chords are what is left: at 16 (M = 2) or 81 points per span they sag by under 2e-3.
      expect(fit.maxError).toBeLessThan(2e-3);

      const open = limitPoints(P, mask, 4, { closed: false });
      const m = open.length / 2;
      const fitOpen = fitControlPolygon(open, 9, mask, { closed: false, iterations: 0, parameters: Float64Array.from({ length: m }, (_, i) => i / (m - 1)) });
      expect(maxDiff(fitOpen.points, P)).toBeLessThan(1e-6);
    });

    it(`finds a ${name} limit curve again from chord-length parameters, with parameter correction`, () => {
      const P = polygon(10);
      const target = limitPoints(P, mask, mask.dilation === 2 ? 7 : 4, { closed: true });
      const first = fitControlPolygon(target, 10, mask, { closed: true, iterations: 0 });
      const fit = fitControlPolygon(target, 10, mask, { closed: true });
      expect(fit.maxError).toBeLessThan(first.maxError / 4);
      expect(fit.maxError).toBeLessThan(1e-3);
      // Sliding the polygon along the curve changes the curve little (GPP's most), so the points are only near.
      expect(maxDiff(fit.points, P)).toBeLessThan(0.05);
    });
  }

  it('recovers an open polygon with interpolated ends', () => {
    const mask = bsplineMask(3, 2);
    const P = Float64Array.from([0, 0, 1, 2, 3, 2.5, 4, 0, 6, 1, 7, 3]);
    const target = curvePoints(P, mask, 5, { closed: false, ends: 'interpolate' });
    const m = target.length / 2;
    const fit = fitControlPolygon(target, 6, mask, { closed: false, ends: 'interpolate', iterations: 0, parameters: Float64Array.from({ length: m }, (_, i) => i / (m - 1)) });
    expect(maxDiff(fit.points, P)).toBeLessThan(1e-6);
  });

  it('fits a circle with an error that shrinks as points are added, measured both ways', () => {
    const mask = bsplineMask(3, 2);
    const target = circle(2000);
    const errors = [6, 12, 24].map((n) => fitControlPolygon(target, n, mask, { closed: true }).maxError);
    expect(errors[1]!).toBeLessThan(errors[0]! / 4);
    expect(errors[2]!).toBeLessThan(errors[1]! / 4);
    // The cubic B-spline circle's radial error is of order (2π/n)^4 / 1000 or so: 24 points are within 1e-4.
    expect(errors[2]!).toBeLessThan(1e-4);
  });

  it('keeps an open curve on the target’s ends: parameter correction lowers the two-sided error, never lets the ends fly off', () => {
    // An S of two quadratic Béziers, (10, 10) → (50, 10) → (90, 10), bulging up then down by 20.
    const target: number[] = [];
    const quad = (p0: readonly number[], p1: readonly number[], p2: readonly number[], from: number) => {
      for (let i = from; i <= 1000; i++) {
        const t = i / 1000;
        for (const d of [0, 1]) target.push((1 - t) ** 2 * p0[d]! + 2 * t * (1 - t) * p1[d]! + t * t * p2[d]!);
      }
    };
    quad([10, 10], [30, 50], [50, 10], 0);
    quad([50, 10], [70, -30], [90, 10], 1);
    const points = Float64Array.from(target);
    for (const mask of [bsplineMask(3, 2), pitolliMask(0.5, 2, 3)]) {
      for (const ends of ['free', 'interpolate'] as const) {
        const plain = fitControlPolygon(points, 8, mask, { closed: false, ends, iterations: 0 }).maxError;
        const corrected = fitControlPolygon(points, 8, mask, { closed: false, ends });
        expect(corrected.maxError, `${ends}`).toBeLessThan(plain);
        // Well under the S's height of 40: the curve stays on the shape.
        expect(corrected.maxError, `${ends}`).toBeLessThan(1);
      }
    }
  });

  it('refuses too few points and bad targets, naming the parameter', () => {
    expect(() => fitControlPolygon(circle(100), 1, bsplineMask(3, 2), { closed: true })).toThrow(/^n must be/);
    expect(() => fitControlPolygon(new Float64Array([0, 0]), 4, bsplineMask(3, 2), { closed: true })).toThrow(/target/);
  });
});

describe('polylineDistance', () => {
  it('is the gap between two concentric circles, either way round', () => {
    expect(polylineDistance(circle(720, 1), true, circle(720, 2), true)).toBeCloseTo(1, 4);
    expect(polylineDistance(circle(720, 2), true, circle(720, 1), true)).toBeCloseTo(1, 4);
  });

  it('is two-sided: a short segment inside a long one is near it, but not the long one near the short one', () => {
    const long = Float64Array.from([0, 0, 10, 0]);
    const short = Float64Array.from([4, 1, 6, 1]);
    expect(polylineDistance(long, false, short, false)).toBeCloseTo(Math.hypot(4, 1), 12);
    expect(polylineDistance(short, false, Float64Array.from([0, 0, 5, 0, 10, 0]), false)).toBeCloseTo(Math.hypot(4, 1), 12);
  });
});
