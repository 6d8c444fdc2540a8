import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bsplineMask, limitPoints, pitolliMask, supportLength, type Mask } from '../../../src/core/index';
import { bsplineExact, closedCurveExact, phiExact, pitolliExact, q, toNumber, type Q } from './exact';

/** The closed polygon Π_c of the first paper: (0,0), (1,0), (1/2,2/3), (1,1), (0,1). */
const PI_C: [Q, Q][] = [[q(0), q(0)], [q(1), q(0)], [q(1, 2), q(2, 3)], [q(1), q(1)], [q(0), q(1)]];
const PI_C_FLOAT = Float64Array.from(PI_C.flat().map(toNumber));

const pointArray = (n: number) =>
  fc.array(fc.double({ min: -100, max: 100, noNaN: true }), { minLength: 2 * n, maxLength: 2 * n }).map((a) => Float64Array.from(a));

const validPitolli = fc
  .tuple(fc.double({ min: 0, max: 1, noNaN: true }), fc.integer({ min: 2, max: 5 }), fc.constantFrom(2, 3))
  .map(([h, N, M]) => pitolliMask(h, N, M));

describe('limitPoints(points, mask, level, { closed })', () => {
  it('gives n·M^level closed points and (n−L+1)·M^level + 1 open points', () => {
    const mask = pitolliMask(0.5, 3, 3);
    const points = new Float64Array(14).map((_, i) => i * i);
    expect(limitPoints(points, mask, 2, { closed: true }).length).toBe(2 * 7 * 9);
    expect(limitPoints(points, mask, 2, { closed: false }).length).toBe(2 * ((7 - 4 + 1) * 9 + 1));
  });

  it('matches the exact closed Chaikin curve of Π_c (exact rational φ and Σ P_k φ(t − k))', () => {
    const J = 4;
    const exact = closedCurveExact(PI_C, phiExact(bsplineExact(2, 2), 2, J), 2, J);
    const points = limitPoints(PI_C_FLOAT, bsplineMask(2, 2), J, { closed: true });
    exact.forEach(([x, y], i) => {
      expect(Math.abs(points[2 * i]! - toNumber(x))).toBeLessThan(1e-12);
      expect(Math.abs(points[2 * i + 1]! - toNumber(y))).toBeLessThan(1e-12);
    });
  });

  it.each([[2, 2], [2, 3], [3, 2]])('matches the exact closed curve of Π_c for Pitolli h = 1/2, N = %i, M = %i', (N, M) => {
    const J = 3;
    const exact = closedCurveExact(PI_C, phiExact(pitolliExact(q(1, 2), N, M), M, J), M, J);
    const points = limitPoints(PI_C_FLOAT, pitolliMask(0.5, N, M), J, { closed: true });
    expect(points.length).toBe(2 * exact.length);
    exact.forEach(([x, y], i) => {
      expect(Math.abs(points[2 * i]! - toNumber(x))).toBeLessThan(1e-12);
      expect(Math.abs(points[2 * i + 1]! - toNumber(y))).toBeLessThan(1e-12);
    });
  });

  it('at a finer level contains the coarser level’s points (every M-th point)', () => {
    fc.assert(
      fc.property(validPitolli, pointArray(8), fc.boolean(), fc.integer({ min: 0, max: 3 }), (mask, points, closed, J) => {
        const coarse = limitPoints(points, mask, J, { closed });
        const fine = limitPoints(points, mask, J + 1, { closed });
        const M = mask.dilation;
        for (let i = 0; i < coarse.length / 2; i++) {
          expect(Math.abs(fine[2 * M * i]! - coarse[2 * i]!)).toBeLessThan(1e-11);
          expect(Math.abs(fine[2 * M * i + 1]! - coarse[2 * i + 1]!)).toBeLessThan(1e-11);
        }
      }),
      { numRuns: 50 },
    );
  });

  it('is affine invariant: limitPoints(A·P + b) = A·limitPoints(P) + b', () => {
    const coefficient = fc.double({ min: -3, max: 3, noNaN: true });
    fc.assert(
      fc.property(validPitolli, pointArray(7), fc.boolean(), fc.array(coefficient, { minLength: 6, maxLength: 6 }), (mask, points, closed, [a, b, c, d, e, f]) => {
        const map = (p: Float64Array) => p.map((v, i) => (i % 2 === 0 ? a! * v + b! * p[i + 1]! + e! : c! * p[i - 1]! + d! * v + f!));
        const left = limitPoints(map(points), mask, 2, { closed });
        const right = map(limitPoints(points, mask, 2, { closed }));
        left.forEach((v, i) => expect(Math.abs(v - right[i]!)).toBeLessThan(1e-10));
      }),
      { numRuns: 50 },
    );
  });

  it('commutes with translation, because the shifts of φ sum to 1', () => {
    const mask = pitolliMask(0.3, 3, 3);
    const moved = PI_C_FLOAT.map((v, i) => v + (i % 2 === 0 ? 5 : -2));
    const base = limitPoints(PI_C_FLOAT, mask, 3, { closed: true });
    limitPoints(moved, mask, 3, { closed: true }).forEach((v, i) => expect(v - base[i]!).toBeCloseTo(i % 2 === 0 ? 5 : -2, 13));
  });

  it('reproduces equally spaced points on a line at the right parameters when N ≥ 5 − M: γ(t) = A + D(t − L/2)', () => {
    for (const mask of [pitolliMask(0.5, 3, 2), pitolliMask(0.25, 2, 3), pitolliMask(0.75, 4, 3), bsplineMask(2, 2)]) {
      const n = 9;
      const points = Float64Array.from({ length: 2 * n }, (_, i) => (i % 2 === 0 ? 1 + 2 * (i / 2) : -3 + 0.5 * ((i - 1) / 2)));
      const J = 3;
      const L = supportLength(mask);
      const curve = limitPoints(points, mask, J, { closed: false });
      for (let i = 0; i < curve.length / 2; i++) {
        const t = L - 1 + i / mask.dilation ** J;
        expect(Math.abs(curve[2 * i]! - (1 + 2 * (t - L / 2)))).toBeLessThan(1e-12);
        expect(Math.abs(curve[2 * i + 1]! - (-3 + 0.5 * (t - L / 2)))).toBeLessThan(1e-12);
      }
    }
  });

  it('for N = 2, M = 2, 0 < h < 1 keeps linear data on its line but not at the parameter-matched positions', () => {
    const mask = pitolliMask(0.5, 2, 2);
    const n = 8;
    const points = Float64Array.from({ length: 2 * n }, (_, i) => (i % 2 === 0 ? i / 2 : 2 * (i / 2 - 0.5) + 1));
    const curve = limitPoints(points, mask, 3, { closed: false });
    let offParameter = 0;
    for (let i = 0; i < curve.length / 2; i++) {
      const [x, y] = [curve[2 * i]!, curve[2 * i + 1]!];
      expect(Math.abs(y - (2 * x + 1))).toBeLessThan(1e-12);
      offParameter = Math.max(offParameter, Math.abs(x - (2 + i / 8 - 1.5)));
    }
    expect(offParameter).toBeGreaterThan(0.01);
  });

  it('keeps a closed curve inside the convex hull of its control points (positive masks)', () => {
    const directions = Array.from({ length: 24 }, (_, j) => [Math.cos((j * Math.PI) / 12), Math.sin((j * Math.PI) / 12)] as const);
    fc.assert(
      fc.property(validPitolli, pointArray(6), (mask: Mask, points) => {
        const curve = limitPoints(points, mask, 3, { closed: true });
        for (const [dx, dy] of directions) {
          let hull = -Infinity;
          for (let i = 0; i < points.length; i += 2) hull = Math.max(hull, dx * points[i]! + dy * points[i + 1]!);
          let reach = -Infinity;
          for (let i = 0; i < curve.length; i += 2) reach = Math.max(reach, dx * curve[i]! + dy * curve[i + 1]!);
          expect(reach).toBeLessThanOrEqual(hull + 1e-9);
        }
      }),
      { numRuns: 40 },
    );
  });
});
