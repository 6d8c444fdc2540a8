import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  bsplineMask, controlPolygon, curveLayout, curvePoints, limitPoints, minimumPoints,
  subdivideLevels, subdivideOnce, supportLength, type Ends, type Mask,
} from '../../../src/core/index';
import { bsplineValue, q, toNumber } from './exact';
import { gppMask, pitolliMask } from './provenMasks';

const masks: fc.Arbitrary<Mask> = fc.oneof(
  fc.tuple(fc.integer({ min: 1, max: 4 }), fc.integer({ min: 2, max: 3 })).map(([N, M]) => bsplineMask(N, M)),
  fc.tuple(fc.double({ min: 0.1, max: 1, noNaN: true }), fc.integer({ min: 2, max: 5 }), fc.constantFrom(2, 3)).map(([h, N, M]) => pitolliMask(h, N, M)),
  fc.integer({ min: 2, max: 4 }).map((m) => gppMask(m, m)),
);

/** A mask, a polygon it accepts, its kind and a level. */
const curves = masks.chain((mask) =>
  fc.record({
    mask: fc.constant(mask),
    closed: fc.boolean(),
    ends: fc.constantFrom<Ends>('free', 'interpolate'),
    extra: fc.integer({ min: 0, max: 5 }),
    level: fc.integer({ min: 0, max: 3 }),
    seed: fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 40, maxLength: 40 }),
  }),
).map((c) => {
  const n = minimumPoints(c.mask, c.closed) + c.extra;
  return { ...c, n, points: Float64Array.from(c.seed.slice(0, 2 * n)) };
});

/** n points of a polygon, not symmetric, so that an off-by-one in the parameter shows. */
const polygonOf = (n: number) => Float64Array.from({ length: 2 * n }, (_, i) => ((i * 7919) % 13) - 6 + (i % 2) * 0.25);

describe('curveLayout(n, mask, level, closed, ends)', () => {
  it('counts n·M^J closed points on [0, n] and (n − L + 1)·M^J + 1 open ones on [L − 1, n], or x ∈ [0, n − L + 1] interpolated', () => {
    const mask = pitolliMask(0.5, 3, 3); // L = 4
    expect(curveLayout(7, mask, 2, true)).toMatchObject({ count: 63, spans: 7, density: 9, domain: [0, 7], first: 0, ends: 'free' });
    expect(curveLayout(7, mask, 2, false, 'free')).toMatchObject({ count: 37, spans: 4, domain: [3, 7], first: 27 });
    expect(curveLayout(7, mask, 2, false, 'interpolate')).toMatchObject({ count: 37, spans: 4, domain: [0, 4], ends: 'interpolate' });
    expect(curveLayout(7, mask, 2, true, 'interpolate').ends).toBe('free');
  });

  it('gives the number of points curvePoints draws and of the level polygon subdivideOnce makes', () => {
    fc.assert(
      fc.property(curves, ({ mask, closed, ends, n, level, points }) => {
        const layout = curveLayout(n, mask, level, closed, ends);
        let polygon: Float64Array = points;
        for (let j = 0; j < level; j++) polygon = subdivideOnce(polygon, mask, { closed });
        expect(polygon.length).toBe(2 * layout.polygonPoints);
        const free = curvePoints(points, mask, level, { closed });
        expect(free.length).toBe(2 * layout.count);
        expect(layout.values).toBe(2 * Math.max(layout.count, layout.polygonPoints));
      }),
      { numRuns: 200 },
    );
  });

  it('refuses too few points, a fractional level and unknown ends with a RangeError naming them', () => {
    const mask = bsplineMask(3, 2); // L = 4
    expect(() => curveLayout(3, mask, 1, false)).toThrow(/at least 4 control points, got 3/);
    expect(() => curveLayout(1, mask, 1, true)).toThrow(/at least 2 control points/);
    expect(() => curveLayout(5, mask, 1.5, true)).toThrow(/level must be an integer/);
    expect(() => curveLayout(5, mask, 1, false, 'clamped' as Ends)).toThrow(/ends must be 'free' or 'interpolate'/);
  });
});

describe('curvePoints(points, mask, level, { closed, ends, out, scratch })', () => {
  it.each([[1, 2], [2, 2], [3, 2], [2, 3], [3, 3]])(
    'puts point i at t = domain[0] + i / M^J on γ(t) = Σ P_k B_N(t − k), closed and open (B-spline N = %i, M = %i)',
    (N, M) => {
      const mask = bsplineMask(N, M);
      for (const closed of [true, false]) {
        const n = minimumPoints(mask, closed) + 2;
        const points = polygonOf(n);
        const J = 2;
        const layout = curveLayout(n, mask, J, closed);
        const curve = curvePoints(points, mask, J, { closed });
        for (let i = 0; i < layout.count; i++) {
          const t = q(layout.domain[0] * layout.density + i, layout.density);
          for (let d = 0; d < 2; d++) {
            let sum = 0;
            // Every shift whose support [k, k + N + 1] holds t; closed polygons repeat with period n.
            for (let k = Math.floor(toNumber(t)) - N - 1; k <= Math.ceil(toNumber(t)); k++) {
              if (!closed && (k < 0 || k >= n)) continue;
              sum += points[2 * (((k % n) + n) % n) + d]! * toNumber(bsplineValue(N, { n: t.n - BigInt(k) * t.d, d: t.d }));
            }
            expect(Math.abs(curve[2 * i + d]! - sum)).toBeLessThan(1e-12);
          }
        }
      }
    },
  );

  it('with interpolated ends runs from P_0 to P_(n−1), and is the free curve of controlPolygon', () => {
    const mask = gppMask(3, 4);
    const points = polygonOf(8);
    const curve = curvePoints(points, mask, 3, { closed: false, ends: 'interpolate' });
    const count = curve.length / 2;
    for (let d = 0; d < 2; d++) {
      expect(Math.abs(curve[d]! - points[d]!)).toBeLessThan(1e-9);
      expect(Math.abs(curve[2 * (count - 1) + d]! - points[14 + d]!)).toBeLessThan(1e-9);
    }
    // Two constructions of one curve (subdivision of Q, and the basis replayed on φ's values): equal to rounding.
    const Q = controlPolygon(points, mask, { closed: false, ends: 'interpolate' });
    const free = curvePoints(Q, mask, 3, { closed: false });
    expect(free.length).toBe(curve.length);
    free.forEach((v, i) => expect(Math.abs(v - curve[i]!)).toBeLessThan(1e-12 * 100));
  });

  it('writes the same doubles into out and through scratch as into fresh arrays, and returns out', () => {
    fc.assert(
      fc.property(curves, ({ mask, closed, n, level, points }) => {
        const layout = curveLayout(n, mask, level, closed);
        const fresh = curvePoints(points, mask, level, { closed });
        const out = new Float64Array(2 * layout.count).fill(7);
        const scratch = new Float64Array(layout.scratch).fill(Number.NaN);
        expect(curvePoints(points, mask, level, { closed, out, scratch })).toBe(out);
        expect(out).toEqual(fresh);
        expect(curvePoints(points, mask, level, { closed, scratch: new Float64Array(1) })).toEqual(fresh);
      }),
      { numRuns: 150 },
    );
  });

  it('refuses an out of the wrong length or on the memory of the points', () => {
    const mask = bsplineMask(2, 2);
    const shared = new Float64Array(8 + 2 * 16);
    const points = shared.subarray(0, 8);
    points.set([0, 0, 1, 0, 1, 1, 0, 1]);
    expect(() => curvePoints(points, mask, 2, { closed: true, out: new Float64Array(31) })).toThrow(/out must have length 32/);
    expect(() => curvePoints(points, mask, 2, { closed: true, out: shared.subarray(8) })).toThrow(/out must not share memory/);
  });

  it('is limitPoints for free ends, and gives interpolated ends only where the mask has a blending B-basis', () => {
    const points = polygonOf(6);
    const mask = pitolliMask(0.5, 2, 3);
    expect(curvePoints(points, mask, 2, { closed: false })).toEqual(limitPoints(points, mask, 2, { closed: false }));
    // h = 0 makes a_0 = 0: no blending B-basis.
    expect(() => curvePoints(points, pitolliMask(0, 2, 2), 2, { closed: false, ends: 'interpolate' })).toThrow(RangeError);
  });
});

describe('subdivideLevels(points, mask, count, { closed, ends, out })', () => {
  it('gives the level-1 … count polygons, each one step of (20) from the one before, of Q = Cᵀ P for interpolated ends', () => {
    fc.assert(
      fc.property(curves, fc.integer({ min: 0, max: 3 }), ({ mask, closed, ends, points }, count) => {
        const levels = subdivideLevels(points, mask, count, { closed, ends });
        expect(levels).toHaveLength(count);
        let polygon: Float64Array = controlPolygon(points, mask, { closed, ends });
        for (const level of levels) {
          polygon = subdivideOnce(polygon, mask, { closed });
          expect(level).toEqual(polygon);
        }
      }),
      { numRuns: 100 },
    );
  });

  it('writes into out arrays of the right length and leaves the points as they were', () => {
    const mask = bsplineMask(3, 2);
    const points = polygonOf(6);
    const before = points.slice();
    const out = [new Float64Array(2 * curveLayout(6, mask, 1, true).polygonPoints), new Float64Array(3)];
    const levels = subdivideLevels(points, mask, 2, { closed: true, out });
    expect(levels[0]).toBe(out[0]);
    expect(levels[1]).not.toBe(out[1]);
    expect(points).toEqual(before);
    expect(supportLength(mask)).toBe(4);
  });
});
