import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bsplineMask, cascadeIterate, gppMask, integerValues, pitolliMask, refinableValues, type Mask } from '../../../src/core/index';
import { bsplineValue, phiExact, pitolliExact, q, toNumber } from './exact';

const fixtures: [string, Mask][] = [
  ['cubic B-spline', bsplineMask(3, 2)],
  ['ternary quadratic B-spline', bsplineMask(2, 3)],
  ['Pitolli h = 0.5, N = 2, M = 2', pitolliMask(0.5, 2, 2)],
  ['Pitolli h = 0.25, N = 2, M = 3', pitolliMask(0.25, 2, 3)],
  ['Pitolli h = 0.75, N = 4, M = 3', pitolliMask(0.75, 4, 3)],
  ['GPP (3, 4)', gppMask(3, 4)],
  ['GPP (5, 7, 2)', gppMask(5, 7, 2)],
];

/** max_i |D+ φ(x_i) − D− φ(x_i)|: how far the one-sided difference quotients at neighbouring points disagree. */
function largestSlopeJump(y: Float64Array, grid: number): number {
  let jump = 0;
  for (let i = 1; i < y.length - 1; i++) jump = Math.max(jump, Math.abs(y[i + 1]! - 2 * y[i]! + y[i - 1]!) * grid);
  return jump;
}

describe('integerValues(mask)', () => {
  it('gives the cubic B-spline values 0, 1/6, 2/3, 1/6, 0 and Chaikin 0, 1/2, 1/2, 0', () => {
    [0, 1 / 6, 2 / 3, 1 / 6, 0].forEach((v, t) => expect(integerValues(bsplineMask(3, 2))[t]).toBeCloseTo(v, 15));
    [0, 1 / 2, 1 / 2, 0].forEach((v, t) => expect(integerValues(bsplineMask(2, 2))[t]).toBeCloseTo(v, 15));
  });
});

describe('refinableValues(mask, level)', () => {
  it('puts x on the grid i/M^level over [0, L]', () => {
    const { x } = refinableValues(bsplineMask(2, 3), 3);
    expect(x.length).toBe(3 * 27 + 1);
    x.forEach((v, i) => expect(v).toBe(i / 27));
  });

  it('agrees with the truncated-power formula for B-splines of degree 1 … 6 with M = 2, 3, 4', () => {
    for (const M of [2, 3, 4]) {
      for (let N = 1; N <= 6; N++) {
        const J = M === 2 ? 5 : 3;
        const { y } = refinableValues(bsplineMask(N, M), J);
        y.forEach((v, i) => expect(Math.abs(v - toNumber(bsplineValue(N, q(i, M ** J))))).toBeLessThan(1e-13));
      }
    }
  });

  it('agrees with exact rational φ for Pitolli masks with rational h (exact eigenvector and refinement)', () => {
    for (const [p, r] of [[1, 2], [1, 4], [3, 4]] as const) {
      for (const M of [2, 3]) {
        for (const N of [2, 3, 4]) {
          const J = M === 2 ? 5 : 3;
          const exact = phiExact(pitolliExact(q(p, r), N, M), M, J);
          const { y } = refinableValues(pitolliMask(p / r, N, M), J);
          expect(y.length).toBe(exact.length);
          exact.forEach((e, i) => expect(Math.abs(y[i]! - toNumber(e))).toBeLessThan(1e-12));
        }
      }
    }
  });

  it.each(fixtures)('%s: a partition of unity, Σ_k φ(x − k) = 1 on the grid', (_, mask) => {
    const J = 4;
    const grid = mask.dilation ** J;
    const { y } = refinableValues(mask, J);
    for (let i = 0; i < grid; i++) {
      let s = 0;
      for (let j = i; j < y.length; j += grid) s += y[j]!;
      expect(Math.abs(s - 1)).toBeLessThan(1e-13);
    }
  });

  it.each(fixtures)('%s: satisfies the refinement equation (18), φ(x) = Σ a_k φ(Mx − k)', (_, mask) => {
    const J = 4;
    const M = mask.dilation;
    const grid = M ** J;
    const { y } = refinableValues(mask, J);
    for (let i = 0; i < y.length; i++) {
      let s = 0;
      mask.coefficients.forEach((a, k) => (s += a * (y[M * i - k * grid] ?? 0)));
      expect(Math.abs(s - y[i]!)).toBeLessThan(1e-13);
    }
  });

  it.each(fixtures)('%s: is symmetric, φ(x) = φ(L − x)', (_, mask) => {
    const { y } = refinableValues(mask, 4);
    y.forEach((v, i) => expect(Math.abs(v - y[y.length - 1 - i]!)).toBeLessThan(1e-13));
  });

  it('at level J+1 contains level J at every M-th point', () => {
    fc.assert(
      fc.property(fc.double({ min: 0, max: 1, noNaN: true }), fc.integer({ min: 2, max: 6 }), fc.constantFrom(2, 3), fc.integer({ min: 0, max: 4 }), (h, N, M, J) => {
        const mask = pitolliMask(h, N, M);
        const coarse = refinableValues(mask, J).y;
        const fine = refinableValues(mask, J + 1).y;
        coarse.forEach((v, i) => expect(Math.abs(fine[M * i]! - v)).toBeLessThan(1e-14));
      }),
      { numRuns: 40 },
    );
  });

  it('φ_{h,2,3} is C¹: neighbouring difference quotients agree better at each finer level', () => {
    const mask = pitolliMask(0.5, 2, 3);
    const jumps = [2, 4, 6, 8, 10].map((J) => largestSlopeJump(refinableValues(mask, J).y, 3 ** J));
    for (let j = 1; j < jumps.length; j++) expect(jumps[j]!).toBeLessThan(0.5 * jumps[j - 1]!);
    expect(jumps.at(-1)!).toBeLessThan(0.03);
  });

  it('φ_{h,2,2} is only C⁰: neighbouring difference quotients keep disagreeing by more than 1', () => {
    const mask = pitolliMask(0.5, 2, 2);
    const jumps = [4, 6, 8, 10, 12].map((J) => largestSlopeJump(refinableValues(mask, J).y, 2 ** J));
    for (let j = 1; j < jumps.length; j++) expect(jumps[j]!).toBeGreaterThanOrEqual(jumps[j - 1]!);
    expect(Math.min(...jumps)).toBeGreaterThan(1);
  });
});

describe('cascadeIterate(mask, level)', () => {
  it.each(fixtures)('%s: converges to refinableValues as the level grows, but is not exact', (_, mask) => {
    const errors = [1, 2, 3, 4, 5].map((J) => {
      const cascade = cascadeIterate(mask, J).y;
      const exact = refinableValues(mask, J).y;
      return exact.reduce((e, v, i) => Math.max(e, Math.abs((cascade[i] ?? 0) - v)), 0);
    });
    for (let j = 1; j < errors.length; j++) expect(errors[j]!).toBeLessThan(errors[j - 1]!);
    expect(errors.at(-1)!).toBeGreaterThan(1e-6);
  });

  it('is the unit impulse subdivided: level 1 is the mask itself', () => {
    const mask = pitolliMask(0.25, 3, 3);
    const { x, y } = cascadeIterate(mask, 1);
    expect(Array.from(y)).toEqual(Array.from(mask.coefficients));
    x.forEach((v, i) => expect(v).toBe(i / 3));
  });
});

describe('refinableValues(mask, level, { out })', () => {
  const cases: [string, Mask, number][] = [
    ['Chaikin', bsplineMask(2, 2), 0],
    ['cubic B-spline', bsplineMask(3, 2), 6],
    ['ternary (17)', bsplineMask(2, 3), 4],
    ['Pitolli h = 0.3, N = 6, M = 3', pitolliMask(0.3, 6, 3), 3],
    ['the box h = 0, N = 2, M = 2', pitolliMask(0, 2, 2), 5],
  ];

  it.each(cases)('fills stale caller-owned arrays with the same doubles as fresh ones (%s, level %i)', (_, mask, level) => {
    const fresh = refinableValues(mask, level);
    const out = { x: new Float64Array(fresh.x.length).fill(Number.NaN), y: new Float64Array(fresh.y.length).fill(7) };
    const filled = refinableValues(mask, level, { out });
    expect(filled.x).toBe(out.x);
    expect(filled.y).toBe(out.y);
    expect(Array.from(filled.x)).toEqual(Array.from(fresh.x));
    expect(Array.from(filled.y)).toEqual(Array.from(fresh.y));
  });

  it('refuses arrays of the wrong length, or x and y on the same memory', () => {
    const mask = bsplineMask(2, 2);
    const count = refinableValues(mask, 2).x.length;
    expect(() => refinableValues(mask, 2, { out: { x: new Float64Array(count), y: new Float64Array(count + 1) } })).toThrow(`out must have length ${count}`);
    const shared = new Float64Array(2 * count);
    expect(() => refinableValues(mask, 2, { out: { x: shared.subarray(0, count), y: shared.subarray(count) } })).toThrow(/must not share memory/);
  });
});
