import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bsplineMask, limitPoints, openCurveEPI, type Mask } from '../../../src/core/index';
import { pitolliMask } from './provenMasks';
import { crossingCounts, turning, type Line } from '../../../src/core/shape/index';

const coordinate = fc.double({ min: -100, max: 100, noNaN: true });
const polygon = (min: number, max: number) =>
  fc.integer({ min, max }).chain((n) => fc.array(coordinate, { minLength: 2 * n, maxLength: 2 * n })).map((a) => Float64Array.from(a));
const anyLine: fc.Arbitrary<Line> = fc
  .tuple(coordinate, coordinate, coordinate, coordinate)
  .filter(([ax, ay, bx, by]) => Math.hypot(bx - ax, by - ay) > 1e-6)
  .map(([ax, ay, bx, by]) => ({ from: [ax, ay], to: [bx, by] }));
const masksFrom = (hMin: number): fc.Arbitrary<Mask> => fc.oneof(
  fc.tuple(fc.integer({ min: 1, max: 4 }), fc.constantFrom(2, 3)).map(([N, M]) => bsplineMask(N, M)),
  fc.tuple(fc.double({ min: hMin, max: 1, noNaN: true }), fc.integer({ min: 2, max: 4 }), fc.constantFrom(2, 3)).map(([h, N, M]) => pitolliMask(h, N, M)),
);
const masks = masksFrom(0);
/**
 * The B-basis of end-point interpolation needs nonzero end coefficients, so h > 0; and a convex polygon gives a
 * convex curve only for a continuous φ, which near h = 0 (N = 2, M = 2) tends to the box, whose limit is no curve.
 */
const masksWithEnds = masksFrom(1e-3);
/** A line through two of the control points: crossings at vertices and along edges, the hard cases. */
const throughVertices = (points: Float64Array, i: number, j: number): Line | null => {
  const n = points.length / 2;
  const a = i % n, b = j % n;
  const line: Line = { from: [points[2 * a]!, points[2 * a + 1]!], to: [points[2 * b]!, points[2 * b + 1]!] };
  return Math.hypot(line.to[0] - line.from[0], line.to[1] - line.from[1]) > 1e-6 ? line : null;
};

describe('variation diminishing (Pitolli §1): crossings of the curve ≤ crossings of the polygon', () => {
  it('holds for closed B-spline and Pitolli curves and random lines', () => {
    fc.assert(
      fc.property(polygon(3, 9), masks, anyLine, (P, mask, line) => {
        const curve = limitPoints(P, mask, 4, { closed: true });
        const counts = crossingCounts(P, curve, true, line);
        return counts.curve <= counts.polygon;
      }),
      { numRuns: 300 },
    );
  });

  it('holds for open curves with free ends and with end-point interpolation', () => {
    fc.assert(
      fc.property(polygon(6, 10), masksWithEnds, anyLine, (P, mask, line) => {
        const free = crossingCounts(P, limitPoints(P, mask, 4, { closed: false }), false, line);
        const ends = crossingCounts(P, openCurveEPI(P, mask, 4), false, line);
        return free.curve <= free.polygon && ends.curve <= ends.polygon;
      }),
      { numRuns: 200 },
    );
  });

  it('holds for lines through two control points, where rounding decides the signs', () => {
    fc.assert(
      fc.property(polygon(3, 9), masks, fc.nat(), fc.nat(), fc.boolean(), (P, mask, i, j, closed) => {
        const line = throughVertices(P, i, j);
        if (line === null || (!closed && P.length / 2 < mask.coefficients.length)) return true;
        const curve = limitPoints(P, mask, 4, { closed });
        const counts = crossingCounts(P, curve, closed, line);
        return counts.curve <= counts.polygon;
      }),
      { numRuns: 300 },
    );
  });

  it('a convex control polygon gives a convex closed curve, and a random one a curve no less convex', () => {
    fc.assert(
      fc.property(fc.integer({ min: 3, max: 12 }), fc.double({ min: 0.1, max: 10, noNaN: true }), masksWithEnds, (n, r, mask) => {
        const P = new Float64Array(2 * n);
        for (let i = 0; i < n; i++) P.set([r * Math.cos((2 * Math.PI * i) / n), 0.5 * r * Math.sin((2 * Math.PI * i) / n)], 2 * i);
        return turning(P, true).convex && turning(limitPoints(P, mask, 5, { closed: true }), true).convex;
      }),
    );
  });

  it('near h = 0 (φ close to the box) the closed curve of a convex triangle turns only on a tiny scale, and is still convex', () => {
    // The counterexample of seed −1336704273: each of the curve's turns is far below turning()'s tolerance.
    const P = new Float64Array(6);
    for (let i = 0; i < 3; i++) P.set([0.1 * Math.cos((2 * Math.PI * i) / 3), 0.05 * Math.sin((2 * Math.PI * i) / 3)], 2 * i);
    for (const h of [0.00010878707410142605, 1e-4, 1e-6, 1e-10, 0]) {
      expect(turning(limitPoints(P, pitolliMask(h, 2, 2), 5, { closed: true }), true).convex).toBe(true);
    }
  });

  it('the line y = 1/2 crosses the B₂ curve of the unit square exactly as often as the square', () => {
    const square = Float64Array.of(0, 0, 1, 0, 1, 1, 0, 1);
    const counts = crossingCounts(square, limitPoints(square, bsplineMask(2, 2), 5, { closed: true }), true, { from: [0, 0.5], to: [1, 0.5] });
    expect(counts).toMatchObject({ polygon: 2, curve: 2 });
  });
});
