import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  bsplineMask, curveLayout, gppMask, limitPoints, minimumPoints, pitolliMask, refinableValues, shiftCurve, type Mask,
} from '../../../src/core/index';

const masks: fc.Arbitrary<Mask> = fc.oneof(
  fc.tuple(fc.integer({ min: 0, max: 4 }), fc.integer({ min: 2, max: 4 })).map(([N, M]) => bsplineMask(N, M)),
  fc
    .tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.integer({ min: 2, max: 6 }), fc.constantFrom(2, 3))
    .map(([h, N, M]) => pitolliMask(h, N, M)),
  fc
    .tuple(fc.integer({ min: 2, max: 5 }), fc.double({ min: 0.01, max: 3, noNaN: true }))
    .map(([m, above]) => gppMask(m, m - 1 + above)),
);

/** A mask, a polygon for it, a level J, a φ level ≥ J, and one control point with its displacement. */
const cases = masks.chain((mask) =>
  fc.record({
    mask: fc.constant(mask),
    closed: fc.boolean(),
    extra: fc.integer({ min: 0, max: 6 }),
    level: fc.integer({ min: 0, max: 3 }),
    finer: fc.integer({ min: 0, max: 2 }),
    seed: fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 2 * 16, maxLength: 2 * 16 }),
    pick: fc.nat(),
    dx: fc.double({ min: -10, max: 10, noNaN: true }),
    dy: fc.double({ min: -10, max: 10, noNaN: true }),
  }),
);

const layoutOf = (mask: Mask, level: number, n: number, closed: boolean) => curveLayout(n, mask, level, closed);

function maxDifference(a: Float64Array, b: Float64Array): number {
  let max = 0;
  for (let i = 0; i < a.length; i++) max = Math.max(max, Math.abs(a[i]! - b[i]!));
  return max;
}

describe('shiftCurve(curve, layout, { index, dx, dy, phi, phiLevel })', () => {
  it('equals limitPoints of the polygon with point index moved by (dx, dy), closed and open, to 1e-12', () => {
    fc.assert(
      fc.property(cases, ({ mask, closed, extra, level, finer, seed, pick, dx, dy }) => {
        const n = minimumPoints(mask, closed) + extra;
        const points = Float64Array.from(seed.slice(0, 2 * n));
        const index = pick % n;
        const moved = points.slice();
        moved[2 * index] = moved[2 * index]! + dx;
        moved[2 * index + 1] = moved[2 * index + 1]! + dy;
        const before = limitPoints(points, mask, level, { closed });
        const phiLevel = level + finer;
        const predicted = shiftCurve(before, layoutOf(mask, level, n, closed), { index, dx, dy, phi: refinableValues(mask, phiLevel), phiLevel });
        const after = limitPoints(moved, mask, level, { closed });
        expect(predicted).not.toBeNull();
        expect(predicted!.length).toBe(after.length);
        expect(maxDifference(predicted!, after)).toBeLessThan(1e-12);
      }),
      { numRuns: 300 },
    );
  });

  it('wraps every copy of φ(t − index − m·n) on a closed polygon with fewer points than the support length', () => {
    // Cubic B-spline, L = 4, on a closed triangle: φ(t − j) overlaps itself once the period n = 3 wraps.
    const mask = bsplineMask(3, 2);
    const points = Float64Array.from([0, 0, 3, 0, 1, 2]);
    const moved = Float64Array.from([0, 0, 4, -2, 1, 2]);
    const level = 3;
    const predicted = shiftCurve(limitPoints(points, mask, level, { closed: true }), layoutOf(mask, level, 3, true), { index: 1, dx: 1, dy: -2, phi: refinableValues(mask, level), phiLevel: level });
    expect(maxDifference(predicted!, limitPoints(moved, mask, level, { closed: true }))).toBeLessThan(1e-12);
  });

  it('moves the Chaikin curve by Δ·φ(t − j) with φ the quadratic B-spline: 1/8, 1/2, 3/4, 1/2, 1/8 at t − j = 1/2 … 5/2', () => {
    const mask = bsplineMask(2, 2);
    const points = new Float64Array(10);
    const curve = limitPoints(points, mask, 1, { closed: true });
    const shifted = shiftCurve(curve, layoutOf(mask, 1, 5, true), { index: 2, dx: 4, dy: 8, phi: refinableValues(mask, 1), phiLevel: 1 })!;
    // γ(i/2) for i = 0 … 9: φ(t − 2) on t ∈ [2, 5] is 0, 1/8, 1/2, 3/4, 1/2, 1/8 at i = 4 … 9 and 0 at t = 5 (i = 0).
    const expected = [0, 0, 0, 0, 0, 1 / 8, 1 / 2, 3 / 4, 1 / 2, 1 / 8];
    const xs = Array.from({ length: 10 }, (_, i) => shifted[2 * i]!);
    const ys = Array.from({ length: 10 }, (_, i) => shifted[2 * i + 1]!);
    xs.forEach((x, i) => expect(x).toBeCloseTo(4 * expected[i]!, 14));
    ys.forEach((y, i) => expect(y).toBeCloseTo(8 * expected[i]!, 14));
  });

  it('returns a new array and leaves the curve and the φ samples as they were', () => {
    const mask = pitolliMask(0.5, 3, 3);
    const points = Float64Array.from({ length: 14 }, (_, i) => Math.sin(i));
    const curve = limitPoints(points, mask, 2, { closed: false });
    const phi = refinableValues(mask, 3);
    const curveCopy = curve.slice();
    const phiCopy = phi.y.slice();
    const shifted = shiftCurve(curve, layoutOf(mask, 2, 7, false), { index: 3, dx: 1, dy: 1, phi, phiLevel: 3 });
    expect(shifted).not.toBe(curve);
    expect(curve).toEqual(curveCopy);
    expect(phi.y).toEqual(phiCopy);
  });

  it('returns null when it cannot predict: φ coarser than the curve, sizes that do not fit, interpolated ends, a point out of range', () => {
    const mask = bsplineMask(2, 2);
    const points = Float64Array.from([0, 0, 1, 0, 1, 1, 0, 1]);
    const curve = limitPoints(points, mask, 3, { closed: true });
    const phi = refinableValues(mask, 3);
    const layout = layoutOf(mask, 3, 4, true);
    expect(shiftCurve(curve, layout, { index: 0, dx: 1, dy: 1, phi: refinableValues(mask, 2), phiLevel: 2 })).toBeNull();
    expect(shiftCurve(curve, layout, { index: 0, dx: 1, dy: 1, phi, phiLevel: 4 })).toBeNull();
    expect(shiftCurve(curve, curveLayout(5, mask, 3, true), { index: 0, dx: 1, dy: 1, phi, phiLevel: 3 })).toBeNull();
    expect(shiftCurve(curve, curveLayout(4, mask, 3, false), { index: 0, dx: 1, dy: 1, phi, phiLevel: 3 })).toBeNull();
    expect(shiftCurve(curve, { ...layout, ends: 'interpolate' }, { index: 0, dx: 1, dy: 1, phi, phiLevel: 3 })).toBeNull();
    expect(shiftCurve(curve, layout, { index: 4, dx: 1, dy: 1, phi, phiLevel: 3 })).toBeNull();
    expect(shiftCurve(curve, layout, { index: -1, dx: 1, dy: 1, phi, phiLevel: 3 })).toBeNull();
    expect(shiftCurve(curve, layout, { index: 1.5, dx: 1, dy: 1, phi, phiLevel: 3 })).toBeNull();
    expect(shiftCurve(curve, layout, { index: 0, dx: Number.NaN, dy: 1, phi, phiLevel: 3 })).toBeNull();
  });
});
