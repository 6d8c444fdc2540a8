import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bsplineMask, gppMask, operatorValues, pitolliMask, type Mask } from '../../../src/core/index';
import { add, mul, phiExact, pitolliExact, q, sub, toNumber, ZERO, type Q } from './exact';

/** The test function (10): (−3.5 − x)(−3.5 + x) on [−3.5, 3.5], 0 outside. */
const testFunction = (x: number): number => (Math.abs(x) <= 3.5 ? (-3.5 - x) * (-3.5 + x) : 0);

const shapePreserving: [string, Mask][] = [
  ['Pitolli h = 0.5, N = 3, M = 2', pitolliMask(0.5, 3, 2)],
  ['Pitolli h = 0.25, N = 2, M = 3', pitolliMask(0.25, 2, 3)],
  ['Pitolli h = 0.75, N = 4, M = 3', pitolliMask(0.75, 4, 3)],
  ['quadratic B-spline', bsplineMask(2, 2)],
  ['GPP (4, 5)', gppMask(4, 5)],
];

describe('operatorValues(f, mask, level, [a, b]), the operator (22), (28)', () => {
  it.each(shapePreserving)('%s: S f reproduces f(x) = 2x + 1 exactly (N ≥ 5 − M)', (_, mask) => {
    const { x, y } = operatorValues((t) => 2 * t + 1, mask, 4, [-2.5, 3]);
    expect(x.length).toBeGreaterThan(0);
    x.forEach((t, i) => expect(Math.abs(y[i]! - (2 * t + 1))).toBeLessThan(1e-12));
  });

  it('for N = 2, M = 2, 0 < h < 1 does not reproduce linear functions (Fig. 7 of the first paper)', () => {
    for (const h of [0.25, 0.5, 0.75]) {
      const { x, y } = operatorValues((t) => 2 * t + 1, pitolliMask(h, 2, 2), 4, [-2, 2]);
      const error = x.reduce((e, t, i) => Math.max(e, Math.abs(y[i]! - (2 * t + 1))), 0);
      expect(error).toBeGreaterThan(0.01);
    }
  });

  it('of the test function (10) matches Σ_k f(ξ_k) φ(x − k) in exact rationals, ξ_k = k + 3/2', () => {
    const M = 3;
    const J = 3;
    const phi = phiExact(pitolliExact(q(1, 2), 2, M), M, J);
    const fExact = (xi: Q): Q => (toNumber(xi) <= -3.5 || toNumber(xi) >= 3.5 ? ZERO : mul(sub(q(-7, 2), xi), add(q(-7, 2), xi)));
    const { x, y } = operatorValues(testFunction, pitolliMask(0.5, 2, M), J, [-6, 6]);
    x.forEach((t, i) => {
      const xi = i - 6 * 27;
      let exact = ZERO;
      for (let k = -12; k <= 12; k++) {
        const w = phi[xi - 27 * k];
        if (w) exact = add(exact, mul(w, fExact(add(q(k), q(3, 2)))));
      }
      expect(t).toBe(xi / 27);
      expect(Math.abs(y[i]! - toNumber(exact))).toBeLessThan(1e-12);
    });
  });

  it.each(shapePreserving)('%s: S f of the test function (10) stays within [0, max f] and vanishes far outside', (_, mask) => {
    const { x, y } = operatorValues(testFunction, mask, 4, [-10, 10]);
    x.forEach((t, i) => {
      expect(y[i]!).toBeGreaterThanOrEqual(-1e-12);
      expect(y[i]!).toBeLessThanOrEqual(12.25 + 1e-12);
      if (Math.abs(t) > 9) expect(y[i]).toBe(0);
    });
  });

  it('samples x on the grid i/M^level inside [a, b], with both ends when they are on the grid', () => {
    fc.assert(
      fc.property(fc.double({ min: -20, max: 20, noNaN: true }), fc.double({ min: 0.01, max: 10, noNaN: true }), fc.constantFrom(2, 3), fc.integer({ min: 0, max: 5 }), (a, width, M, J) => {
        const b = a + width;
        const { x, y } = operatorValues(() => 1, pitolliMask(0.5, 3, M), J, [a, b]);
        const grid = M ** J;
        expect(y.length).toBe(x.length);
        x.forEach((t, i) => {
          expect(t).toBe(Math.round(t * grid) / grid);
          if (i > 0) expect(Math.round((t - x[i - 1]!) * grid)).toBe(1);
          expect(t).toBeGreaterThanOrEqual(a);
          expect(t).toBeLessThanOrEqual(b);
        });
        if (x.length > 0) {
          expect(x[0]! - 1 / grid).toBeLessThan(a);
          expect(x.at(-1)! + 1 / grid).toBeGreaterThan(b);
        }
      }),
    );
    const { x } = operatorValues(() => 1, bsplineMask(2, 3), 2, [-1, 2]);
    expect(x[0]).toBe(-1);
    expect(x.at(-1)).toBe(2);
    expect(x.length).toBe(3 * 9 + 1);
  });

  it('gives a monotone S f for monotone data and shape-preserving masks', () => {
    fc.assert(
      fc.property(fc.constantFrom(...shapePreserving.map(([, m]) => m)), fc.array(fc.double({ min: 0, max: 5, noNaN: true }), { minLength: 30, maxLength: 30 }), (mask, steps) => {
        const levels = steps.map((_, i) => steps.slice(0, i + 1).reduce((s, v) => s + v, 0));
        const f = (t: number) => levels[Math.min(29, Math.max(0, Math.floor(t) + 15))]!;
        const { y } = operatorValues(f, mask, 3, [-8, 8]);
        for (let i = 1; i < y.length; i++) expect(y[i]! - y[i - 1]!).toBeGreaterThanOrEqual(-1e-9);
      }),
      { numRuns: 50 },
    );
  });

  it('gives a convex S f for convex data and shape-preserving masks', () => {
    fc.assert(
      fc.property(fc.constantFrom(...shapePreserving.map(([, m]) => m)), fc.double({ min: 0.1, max: 3, noNaN: true }), fc.double({ min: -4, max: 4, noNaN: true }), (mask, c, s) => {
        const { y } = operatorValues((t) => Math.abs(t - s) * c + 0.1 * (t - s) ** 2, mask, 3, [-6, 6]);
        for (let i = 1; i < y.length - 1; i++) expect(y[i + 1]! - 2 * y[i]! + y[i - 1]!).toBeGreaterThanOrEqual(-1e-9);
      }),
      { numRuns: 50 },
    );
  });
});
