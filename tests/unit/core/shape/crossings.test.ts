import { describe, expect, it } from 'vitest';
import { crossingCounts, lineCrossings, signedDistances, strictSignChanges, type Line } from '../../../../src/core/shape/index';

const SQUARE = Float64Array.of(0, 0, 1, 0, 1, 1, 0, 1);
const ZIGZAG = Float64Array.of(0, 0, 1, 2, 2, 0, 3, 2, 4, 0);
const line = (ax: number, ay: number, bx: number, by: number): Line => ({ from: [ax, ay], to: [bx, by] });
const TOL = 1e-9;

describe('strictSignChanges(values, cyclic, tolerance)', () => {
  it('counts strict sign changes and skips zeros, as S⁻ in (2)', () => {
    expect(strictSignChanges([1, -1, 1], false, 0)).toBe(2);
    expect(strictSignChanges([1, 0, 0, -2], false, 0)).toBe(1);
    expect(strictSignChanges([1, 0, 1], false, 0)).toBe(0);
    expect(strictSignChanges([0, 0, 0], false, 0)).toBe(0);
    expect(strictSignChanges([], true, 0)).toBe(0);
  });

  it('treats entries within the tolerance as zeros', () => {
    expect(strictSignChanges([1, -1e-12, 1], false, 1e-9)).toBe(0);
    expect(strictSignChanges([1, -1e-12, 1], false, 0)).toBe(2);
  });

  it('closes a cyclic sequence, so its count is even', () => {
    expect(strictSignChanges([1, 1, -1], false, 0)).toBe(1);
    expect(strictSignChanges([1, 1, -1], true, 0)).toBe(2);
    expect(strictSignChanges([-1, 0, 1, 0], true, 0)).toBe(2);
  });

  it('rejects a negative or NaN tolerance with a RangeError naming it', () => {
    expect(() => strictSignChanges([1], false, -1)).toThrow(/tolerance/);
    expect(() => strictSignChanges([1], false, Number.NaN)).toThrow(RangeError);
  });
});

describe('signedDistances(points, line)', () => {
  it('is the distance from the line, positive on its left', () => {
    // Line y = x, direction (1,1)/√2: (0,1) is √2/2 to the left, (1,0) √2/2 to the right.
    const d = signedDistances(Float64Array.of(0, 1, 1, 0, 3, 3), line(0, 0, 2, 2));
    expect(d[0]).toBeCloseTo(Math.SQRT1_2, 15);
    expect(d[1]).toBeCloseTo(-Math.SQRT1_2, 15);
    expect(d[2]).toBe(0);
  });

  it('rejects a line whose two points coincide, and odd-length or non-finite points', () => {
    expect(() => signedDistances(SQUARE, line(1, 1, 1, 1))).toThrow(/line must have two distinct points/);
    expect(() => signedDistances(Float64Array.of(1, 2, 3), line(0, 0, 1, 0))).toThrow(/even length/);
    expect(() => signedDistances(Float64Array.of(1, Number.NaN), line(0, 0, 1, 0))).toThrow(/points\[1\]/);
    expect(() => signedDistances(SQUARE, line(0, 0, Number.POSITIVE_INFINITY, 0))).toThrow(/line.to x/);
  });
});

describe('lineCrossings(points, closed, line, tolerance)', () => {
  it('a line through the middle of a square crosses it twice', () => {
    expect(lineCrossings(SQUARE, true, line(-1, 0.5, 2, 0.5), TOL)).toBe(2);
    expect(lineCrossings(SQUARE, true, line(0.5, -3, 0.5, 7), TOL)).toBe(2);
  });

  it('a line beside the square does not cross it', () => {
    expect(lineCrossings(SQUARE, true, line(-1, 2, 2, 2), TOL)).toBe(0);
  });

  it('counts a whole line, not the drawn segment', () => {
    expect(lineCrossings(SQUARE, true, line(10, 0.5, 11, 0.5), TOL)).toBe(2);
  });

  it('a horizontal line crosses a zig-zag of four edges four times, open', () => {
    expect(lineCrossings(ZIGZAG, false, line(0, 1, 1, 1), TOL)).toBe(4);
    // Closing the zig-zag adds the edge (4,0)→(0,0), which stays below the line.
    expect(lineCrossings(ZIGZAG, true, line(0, 1, 1, 1), TOL)).toBe(4);
  });

  it('a diagonal through two opposite vertices of a square crosses it twice, once per vertex', () => {
    expect(lineCrossings(SQUARE, true, line(0, 0, 1, 1), TOL)).toBe(2);
  });

  it('a line touching a square along an edge or at one vertex does not cross it', () => {
    expect(lineCrossings(SQUARE, true, line(0, 1, 1, 1), TOL)).toBe(0);
    expect(lineCrossings(SQUARE, true, line(1, 0, 2, 1), TOL)).toBe(0);
  });

  it('an open polyline through a vertex counts one crossing there, and a tangent at a vertex none', () => {
    expect(lineCrossings(Float64Array.of(-1, -1, 0, 0, 1, 1), false, line(-1, 0, 1, 0), TOL)).toBe(1);
    expect(lineCrossings(Float64Array.of(-1, 1, 0, 0, 1, 1), false, line(-1, 0, 1, 0), TOL)).toBe(0);
  });
});

describe('crossingCounts(polygon, curve, closed, line)', () => {
  it('does not count rounding-level dips of a tangent curve as crossings', () => {
    // A curve touching y = 0 from above, with one sample 1e-17 below, as rounding would leave it.
    const curve = Float64Array.of(-1, 1, -0.5, 0.25, 0, -1e-17, 0.5, 0.25, 1, 1);
    const polygon = Float64Array.of(-1, 1, 0, -1, 1, 1);
    expect(crossingCounts(polygon, curve, false, line(-2, 0, 2, 0))).toMatchObject({ polygon: 2, curve: 0 });
  });

  it('scales its zero band with the size of the scene', () => {
    const big = 1e6;
    const polygon = Float64Array.of(-big, big, big, big);
    const counts = crossingCounts(polygon, polygon, false, line(-big, 0, big, 0));
    expect(counts.tolerance).toBeGreaterThan(1e-9 * big);
    expect(counts.tolerance).toBeLessThan(1e-8 * big);
  });
});
