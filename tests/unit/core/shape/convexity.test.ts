import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { turning } from '../../../../src/core/shape/index';

const SQUARE = Float64Array.of(0, 0, 1, 0, 1, 1, 0, 1);
const reversed = (p: Float64Array) => {
  const out = new Float64Array(p.length);
  for (let i = 0; i < p.length; i += 2) out.set([p[i]!, p[i + 1]!], p.length - 2 - i);
  return out;
};

describe('turning(points, closed)', () => {
  it('a counter-clockwise square is convex, turns left and turns 2π in all', () => {
    const t = turning(SQUARE, true);
    expect(t).toMatchObject({ convex: true, oneWay: true, direction: 1 });
    expect(t.totalTurn).toBeCloseTo(2 * Math.PI, 12);
  });

  it('a clockwise square is convex and turns right', () => {
    expect(turning(reversed(SQUARE), true)).toMatchObject({ convex: true, direction: -1 });
  });

  it('a dart (arrowhead quadrilateral) is not convex', () => {
    expect(turning(Float64Array.of(0, 0, 2, 1, 0, 2, 0.5, 1), true)).toMatchObject({ convex: false, oneWay: false });
  });

  it('the polygon Π_c of the paper is not convex', () => {
    expect(turning(Float64Array.of(0, 0, 1, 0, 0.5, 2 / 3, 1, 1, 0, 1), true).convex).toBe(false);
  });

  it('collinear points on the edges and a repeated vertex leave a square convex', () => {
    const square = Float64Array.of(0, 0, 0.5, 0, 1, 0, 1, 0, 1, 0.3, 1, 1, 0.25, 1, 0, 1, 0, 0);
    expect(turning(square, true)).toMatchObject({ convex: true, direction: 1 });
  });

  it('collinear points only (a flat polygon) are not convex: the polygon doubles back', () => {
    expect(turning(Float64Array.of(0, 0, 1, 1, 2, 2), true).convex).toBe(false);
    expect(turning(Float64Array.of(0, 0, 1, 1, 2, 2), false)).toMatchObject({ oneWay: true, direction: 0 });
  });

  it('a pentagram turns one way but winds twice, so it is not convex', () => {
    const star = new Float64Array(10);
    for (let i = 0; i < 5; i++) star.set([Math.cos((4 * Math.PI * i) / 5), Math.sin((4 * Math.PI * i) / 5)], 2 * i);
    const t = turning(star, true);
    expect(t.oneWay).toBe(true);
    expect(t.convex).toBe(false);
    expect(t.totalTurn).toBeCloseTo(4 * Math.PI, 12);
  });

  it('a tiny jitter of collinear edge points, far below the size, keeps a square convex', () => {
    fc.assert(
      fc.property(fc.array(fc.double({ min: -1e-12, max: 1e-12, noNaN: true }), { minLength: 4, maxLength: 4 }), (j) => {
        const p = Float64Array.of(0, 0, 0.5, j[0]!, 1, 0, 1 + j[1]!, 0.5, 1, 1, 0.5, 1 + j[2]!, 0, 1, j[3]!, 0.5);
        return turning(p, true).convex && turning(p.map((v) => 1e6 * v), true).convex;
      }),
    );
  });

  it('a dent of 1e-3 of the size is not ignored', () => {
    expect(turning(Float64Array.of(0, 0, 0.5, 1e-3, 1, 0, 1, 1, 0, 1), true).convex).toBe(false);
  });

  it('every regular n-gon is convex in both orientations, and an open arc turns one way', () => {
    fc.assert(
      fc.property(fc.integer({ min: 3, max: 200 }), fc.double({ min: 1e-3, max: 1e3, noNaN: true }), (n, r) => {
        const p = new Float64Array(2 * n);
        for (let i = 0; i < n; i++) p.set([r * Math.cos((2 * Math.PI * i) / n), r * Math.sin((2 * Math.PI * i) / n)], 2 * i);
        return turning(p, true).convex && turning(reversed(p), true).convex && turning(p, false).oneWay;
      }),
    );
  });

  it('a circle sampled so densely that every turn is below the tolerance is still convex, both ways round', () => {
    const n = 200_000;
    const p = new Float64Array(2 * n);
    for (let i = 0; i < n; i++) p.set([Math.cos((2 * Math.PI * i) / n), Math.sin((2 * Math.PI * i) / n)], 2 * i);
    expect(turning(p, true)).toMatchObject({ convex: true, direction: 1 });
    expect(turning(reversed(p), true)).toMatchObject({ convex: true, direction: -1 });
  });

  it('a triangle whose corners are rounded on a scale of 1e-7 of its size (each turn below the tolerance) is convex', () => {
    const corners = [[1, 0], [-0.5, 0.75], [-0.5, -0.75]] as const;
    const points: number[] = [];
    corners.forEach(([x, y], k) => {
      const [nx, ny] = corners[(k + 1) % 3]!;
      const [px, py] = corners[(k + 2) % 3]!;
      const inAngle = Math.atan2(y - py, x - px), outAngle = Math.atan2(ny - y, nx - x);
      const sweep = ((outAngle - inAngle + 3 * Math.PI) % (2 * Math.PI)) - Math.PI;
      for (let s = 0; s <= 64; s++) {
        const a = inAngle - Math.PI / 2 + (sweep * s) / 64;
        points.push(x + 1e-7 * Math.cos(a), y + 1e-7 * Math.sin(a));
      }
    });
    expect(turning(Float64Array.from(points), true).convex).toBe(true);
  });

  it('an open S-curve does not turn one way', () => {
    expect(turning(Float64Array.of(0, 0, 1, 1, 2, 1, 3, 2), false)).toMatchObject({ oneWay: false, convex: false });
  });

  it('rejects non-finite points with a RangeError naming the entry', () => {
    expect(() => turning(Float64Array.of(0, 0, Number.NaN, 1), true)).toThrow(/points\[2\]/);
  });
});
