import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { fitTransform, matrixAttribute, pointBounds, toData, toScreen, withNearCoordinates, type ViewTransform } from '../../../../src/ui/editor/viewTransform';
import type { Point } from '../../../../src/state/types';

describe('toScreen and toData', () => {
  it('put data y up: a larger y is higher on screen', () => {
    const t: ViewTransform = { k: 100, x: 10, y: 300 };
    expect(toScreen(t, [0, 0])).toEqual([10, 300]);
    expect(toScreen(t, [1, 2])).toEqual([110, 100]);
  });

  it('are inverse to each other', () => {
    const number = fc.double({ min: -1e4, max: 1e4, noNaN: true });
    fc.assert(
      fc.property(fc.double({ min: 1e-3, max: 1e4, noNaN: true }), number, number, number, number, (k, x, y, u, v) => {
        const [a, b] = toData({ k, x, y }, toScreen({ k, x, y }, [u, v]));
        expect(a).toBeCloseTo(u, 6);
        expect(b).toBeCloseTo(v, 6);
      }),
    );
  });

  it('agree with the SVG matrix the data layer is drawn with', () => {
    const t: ViewTransform = { k: 2.5, x: -7, y: 40 };
    const [a, b, c, d, e, f] = (matrixAttribute(t).match(/-?[\d.]+/g) ?? []).map(Number) as number[];
    const p: Point = [3, -1.5];
    expect([a! * p[0] + c! * p[1] + e!, b! * p[0] + d! * p[1] + f!]).toEqual(toScreen(t, p));
  });
});

describe('pointBounds', () => {
  it('is the smallest box around the points, null for none', () => {
    expect(pointBounds([[1, 5], [-2, 3], [0, 7]])).toEqual({ minX: -2, minY: 3, maxX: 1, maxY: 7 });
    expect(pointBounds([])).toBeNull();
  });
});

describe('fitTransform', () => {
  it('centres the unit square and fits its taller side inside the margin', () => {
    const t = fitTransform({ minX: 0, minY: 0, maxX: 1, maxY: 1 }, 400, 300, 50);
    // Available 300 × 200 px, so 200 px per unit; centre (0.5, 0.5) at (200, 150).
    expect(t).toEqual({ k: 200, x: 100, y: 250 });
    expect(toScreen(t, [0, 0])).toEqual([100, 250]);
    expect(toScreen(t, [1, 1])).toEqual([300, 50]);
  });

  it('keeps every point inside the margin and touches it on at least one axis', () => {
    const coordinate = fc.double({ min: -1e3, max: 1e3, noNaN: true });
    const size = fc.integer({ min: 200, max: 3000 });
    fc.assert(
      fc.property(coordinate, coordinate, fc.double({ min: 1e-3, max: 1e3, noNaN: true }), fc.double({ min: 1e-3, max: 1e3, noNaN: true }), size, size,
        (minX, minY, w, h, width, height) => {
          const margin = 40;
          const t = fitTransform({ minX, minY, maxX: minX + w, maxY: minY + h }, width, height, margin);
          const [left, bottom] = toScreen(t, [minX, minY]);
          const [right, top] = toScreen(t, [minX + w, minY + h]);
          const slack = 1e-6 * Math.max(width, height);
          expect(left).toBeGreaterThanOrEqual(margin - slack);
          expect(right).toBeLessThanOrEqual(width - margin + slack);
          expect(top).toBeGreaterThanOrEqual(margin - slack);
          expect(bottom).toBeLessThanOrEqual(height - margin + slack);
          const tight = Math.min(Math.abs(left - margin), Math.abs(top - margin));
          expect(tight).toBeLessThanOrEqual(slack);
        }),
    );
  });

  it('frames a single point as one data unit across the shorter side, centred', () => {
    const t = fitTransform({ minX: 2, minY: 3, maxX: 2, maxY: 3 }, 500, 300, 50);
    expect(t.k).toBe(200);
    expect(toScreen(t, [2, 3])).toEqual([250, 150]);
  });

  it('fits a horizontal segment by its width alone', () => {
    const t = fitTransform({ minX: -1, minY: 0, maxX: 1, maxY: 0 }, 500, 300, 50);
    expect(t.k).toBe(200);
    expect(toScreen(t, [0, 0])).toEqual([250, 150]);
  });

  it('gives a finite positive scale for a container not laid out yet', () => {
    const t = fitTransform({ minX: 0, minY: 0, maxX: 1, maxY: 1 }, 0, 0, 40);
    expect(Number.isFinite(t.k) && t.k > 0).toBe(true);
    expect(Number.isFinite(t.x) && Number.isFinite(t.y)).toBe(true);
  });
});

describe('withNearCoordinates(bounds, xy)', () => {
  const square = { minX: 0, minY: 0, maxX: 1, maxY: 1 };

  it('grows the box to a curve that overshoots its polygon', () => {
    expect(withNearCoordinates(square, Float64Array.of(-0.1, 0.5, 0.5, 1.2))).toEqual({ minX: -0.1, minY: 0, maxX: 1, maxY: 1.2 });
  });

  it('leaves out points more than a span from the box, a stale frame of another design', () => {
    expect(withNearCoordinates(square, Float64Array.of(40, 40, 0.5, -0.05))).toEqual({ minX: 0, minY: -0.05, maxX: 1, maxY: 1 });
  });

  it('skips NaN pairs and never shrinks the box', () => {
    expect(withNearCoordinates(square, Float64Array.of(Number.NaN, 0.5, 0.5, 0.5))).toEqual(square);
  });
});
