import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { nearestPoint } from '../../../../src/ui/designer/nearestPoint';

// Thousandths: squared distances of doubles near 1e-162 would underflow to equal zeros.
const coordinate = fc.integer({ min: -1e6, max: 1e6 }).map((v) => v / 1000);
const point = fc.tuple(coordinate, coordinate);

describe('nearestPoint(xy, p)', () => {
  it('finds a point no farther from p than any other, and reports its distance', () => {
    fc.assert(
      fc.property(fc.array(point, { minLength: 1, maxLength: 80 }), point, (list, p) => {
        const xy = Float64Array.from(list.flat());
        const found = nearestPoint(xy, p)!;
        const distances = list.map(([x, y]) => Math.hypot(x - p[0], y - p[1]));
        expect(found.distance).toBeCloseTo(distances[found.index]!, 9);
        for (const d of distances) expect(found.distance).toBeLessThanOrEqual(d * (1 + 1e-12) + 1e-12);
        // The first of equals.
        expect(distances.findIndex((d) => d <= found.distance * (1 + 1e-12) + 1e-12)).toBe(found.index);
      }),
    );
  });

  it('gives null for no points, or when the nearest is beyond maxDistance', () => {
    expect(nearestPoint([], [0, 0])).toBeNull();
    expect(nearestPoint([3, 4], [0, 0], 4.999)).toBeNull();
    expect(nearestPoint([3, 4], [0, 0], 5)).toEqual({ index: 0, distance: 5 });
  });
});
