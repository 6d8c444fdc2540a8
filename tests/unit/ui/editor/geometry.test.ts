import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { distanceToSegment, insertionIndex, nearestEdge, projectionParameter } from '../../../../src/ui/editor/geometry';
import type { Point } from '../../../../src/state/types';

const square: Point[] = [[0, 0], [4, 0], [4, 4], [0, 4]];

describe('projectionParameter and distanceToSegment', () => {
  it('project onto the segment and clamp beyond its ends', () => {
    expect(projectionParameter([0, 0], [4, 0], [1, 3])).toBe(0.25);
    expect(projectionParameter([0, 0], [4, 0], [-2, 1])).toBe(0);
    expect(projectionParameter([0, 0], [4, 0], [9, 1])).toBe(1);
    expect(distanceToSegment([0, 0], [4, 0], [1, 3])).toBe(3);
    expect(distanceToSegment([0, 0], [4, 0], [7, 4])).toBe(5);
  });

  it('treat a segment of two equal points as that point', () => {
    expect(projectionParameter([1, 1], [1, 1], [4, 5])).toBe(0);
    expect(distanceToSegment([1, 1], [1, 1], [4, 5])).toBe(5);
  });
});

describe('nearestEdge', () => {
  it('finds the closing edge of a closed polygon, and no closing edge for an open one', () => {
    expect(nearestEdge(square, true, [-1, 2])).toEqual({ index: 3, t: 0.5, distance: 1 });
    expect(nearestEdge(square, false, [-1, 2])).toMatchObject({ index: 0, t: 0 });
  });

  it('is null with fewer than two points', () => {
    expect(nearestEdge([], false, [0, 0])).toBeNull();
    expect(nearestEdge([[1, 1]], true, [0, 0])).toBeNull();
  });

  it('is never farther than the nearest control point', () => {
    const coordinate = fc.double({ min: -100, max: 100, noNaN: true });
    const point = fc.tuple(coordinate, coordinate);
    fc.assert(
      fc.property(fc.array(point, { minLength: 2, maxLength: 12 }), fc.boolean(), point, (points, closed, p) => {
        const edge = nearestEdge(points, closed, p);
        const nearestVertex = Math.min(...points.map((q) => Math.hypot(q[0] - p[0], q[1] - p[1])));
        expect(edge).not.toBeNull();
        expect(edge!.distance).toBeLessThanOrEqual(nearestVertex + 1e-9);
      }),
    );
  });
});

describe('insertionIndex', () => {
  it('inserts after the first endpoint of the edge clicked on', () => {
    expect(insertionIndex(square, false, [2, 0])).toBe(1);
    expect(insertionIndex(square, false, [4, 1])).toBe(2);
    expect(insertionIndex(square, false, [2, 4.5])).toBe(3);
  });

  it('inserts on the closing edge of a closed polygon after the last point', () => {
    expect(insertionIndex(square, true, [0, 2])).toBe(4);
    expect(insertionIndex(square, true, [-3, 1])).toBe(4);
  });

  it('prepends or appends beyond the ends of an open polygon', () => {
    const open: Point[] = [[0, 0], [1, 0], [2, 0]];
    expect(insertionIndex(open, false, [-1, 0.2])).toBe(0);
    expect(insertionIndex(open, false, [3, -0.5])).toBe(3);
    expect(insertionIndex(open, false, [0.5, 1])).toBe(1);
  });

  it('appends when there is no edge yet', () => {
    expect(insertionIndex([], false, [5, 5])).toBe(0);
    expect(insertionIndex([[1, 1]], true, [5, 5])).toBe(1);
  });

  it('puts a point at the middle of edge i of a convex polygon at index i + 1', () => {
    // Points on a circle at increasing angles form a convex polygon, so an edge's midpoint lies on that edge only.
    const angles = fc.uniqueArray(fc.integer({ min: 0, max: 359 }), { minLength: 3, maxLength: 20 }).map((a) => a.sort((x, y) => x - y));
    fc.assert(
      fc.property(angles, fc.boolean(), fc.nat(), (degrees, closed, pick) => {
        // An open polygon keeps to a half circle, so it stays a convex arc.
        const points: Point[] = degrees.map((d) => {
          const theta = ((closed ? d : d / 2) * Math.PI) / 180;
          return [Math.cos(theta), Math.sin(theta)];
        });
        const edges = closed ? points.length : points.length - 1;
        const i = pick % edges;
        const a = points[i] as Point;
        const b = points[(i + 1) % points.length] as Point;
        expect(insertionIndex(points, closed, [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2])).toBe(i + 1);
      }),
    );
  });
});
