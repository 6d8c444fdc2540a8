import fc from 'fast-check';
import { afterAll, describe, expect, it } from 'vitest';
import {
  cascadeIterate,
  customMask,
  integerValues,
  limitPoints,
  maskInfo,
  openCurveEPI,
  operatorValues,
  refinableValues,
  subdivideOnce,
  type Mask,
} from '../../../src/core/index';

// Every call on generated hand-made masks, points and levels either returns valid output or throws a
// RangeError, and within a second (no hang). Issue 12 asks for more than 5,000 generated inputs in all.
let inputs = 0;
const TIME_LIMIT_MS = 1000;

/** Runs the call: a RangeError passes; anything returned must satisfy `valid`; any other throw fails. */
function validOrRangeError<T>(call: () => T, valid: (value: T) => void): void {
  inputs++;
  const start = performance.now();
  let value: T;
  try {
    value = call();
  } catch (error) {
    expect(performance.now() - start).toBeLessThan(TIME_LIMIT_MS);
    if (!(error instanceof RangeError)) throw error;
    expect(error.message.length).toBeGreaterThan(10);
    return;
  }
  expect(performance.now() - start).toBeLessThan(TIME_LIMIT_MS);
  valid(value);
}

const allFinite = (values: ArrayLike<number>): boolean => Array.from(values).every(Number.isFinite);

const finiteCoefficient = fc.oneof(
  fc.integer({ min: -8, max: 16 }).map((v) => v / 8),
  fc.double({ min: -3, max: 3, noNaN: true, noDefaultInfinity: true }),
  fc.constant(0),
);
const anyCoefficient = fc.oneof(
  { weight: 8, arbitrary: finiteCoefficient },
  { weight: 1, arbitrary: fc.constantFrom(Number.NaN, Infinity, -Infinity, 1e300, -1e300, 5e-324) },
);
const goodDilation = fc.constantFrom(2, 3, 4);
const anyDilation = fc.oneof({ weight: 4, arbitrary: goodDilation }, { weight: 1, arbitrary: fc.constantFrom(0, 1, 2.5, -2, Number.NaN, 65, 1e9) });

/** A hand-made mask, well formed or not. */
const rawMask: fc.Arbitrary<Mask> = fc
  .record({ a: fc.array(anyCoefficient, { maxLength: 12 }), M: anyDilation })
  .map(({ a, M }) => ({ coefficients: Float64Array.from(a), dilation: M }));

/** Random finite coefficients with each phase shifted to sum to 1: masks that pass the sum rule, convergent or not. */
const sumRuleMask: fc.Arbitrary<Mask> = fc
  .record({ a: fc.array(finiteCoefficient, { minLength: 2, maxLength: 12 }), M: goodDilation })
  .map(({ a, M }) => {
    const c = Float64Array.from(a);
    for (let r = 0; r < M; r++) {
      const members = [...c.keys()].filter((k) => k % M === r);
      const sum = members.reduce((s, k) => s + c[k]!, 0);
      for (const k of members) c[k]! += (1 - sum) / members.length;
    }
    return { coefficients: c, dilation: M };
  });

const mask = fc.oneof(rawMask, sumRuleMask, sumRuleMask);
const coordinate = fc.oneof(
  { weight: 12, arbitrary: fc.double({ min: -10, max: 10, noNaN: true }) },
  { weight: 1, arbitrary: fc.constantFrom(Number.NaN, Infinity, -Infinity, 1e308, -1e308) },
);
const points = fc.array(coordinate, { maxLength: 24 }).map((p) => Float64Array.from(p));
const level = fc.oneof({ weight: 6, arbitrary: fc.integer({ min: 0, max: 6 }) }, { weight: 1, arbitrary: fc.constantFrom(-1, 1.5, Number.NaN, 40, 1e9) });
const closed = fc.boolean();

describe('every public function on generated input returns valid output or throws a RangeError, within a second', () => {
  it('subdivideOnce(points, mask, { closed })', () => {
    fc.assert(
      fc.property(points, mask, closed, (p, m, c) =>
        validOrRangeError(
          () => subdivideOnce(p, m, { closed: c }),
          (out) => {
            const n = p.length / 2;
            expect(out.length).toBe(2 * (c ? m.dilation * n : m.dilation * (n - 1) + m.coefficients.length));
            expect(allFinite(out)).toBe(true);
          },
        ),
      ),
      { numRuns: 1500 },
    );
  });

  it('limitPoints(points, mask, level, { closed })', () => {
    fc.assert(
      fc.property(points, mask, level, closed, (p, m, J, c) =>
        validOrRangeError(
          () => limitPoints(p, m, J, { closed: c }),
          (out) => {
            expect(out.length % 2).toBe(0);
            expect(out.length).toBeGreaterThan(0);
            expect(allFinite(out)).toBe(true);
          },
        ),
      ),
      { numRuns: 1200 },
    );
  });

  it('limitPoints and openCurveEPI reproduce a constant polygon for every sum-rule mask (the shifts add up to 1)', () => {
    fc.assert(
      fc.property(sumRuleMask, fc.integer({ min: 2, max: 14 }), fc.integer({ min: 0, max: 4 }), closed, (m, n, J, c) => {
        const P = Float64Array.from({ length: 2 * n }, (_, i) => (i % 2 === 0 ? 3 : -2));
        const check = (curve: Float64Array) => {
          const size = Math.max(1, ...Array.from(curve, Math.abs));
          curve.forEach((v, i) => expect(Math.abs(v - P[i % 2]!)).toBeLessThan(1e-9 * size));
        };
        validOrRangeError(() => limitPoints(P, m, J, { closed: c }), check);
        validOrRangeError(() => openCurveEPI(P, m, J), check);
      }),
      { numRuns: 400 },
    );
  });

  it('refinableValues, cascadeIterate and integerValues(mask)', () => {
    fc.assert(
      fc.property(mask, level, (m, J) => {
        validOrRangeError(
          () => refinableValues(m, J),
          ({ x, y }) => {
            expect(x.length).toBe(y.length);
            expect(allFinite(x) && allFinite(y)).toBe(true);
            // The sum rule makes the shifts add up to 1 at every sample: Σ_k φ(x_i + k) = 1 for x_i in [0, 1).
            const per = m.dilation ** J;
            const size = Math.max(1, ...Array.from(y, Math.abs));
            for (let i = 0; i < per; i++) {
              let sum = 0;
              for (let j = i; j < y.length; j += per) sum += y[j]!;
              expect(Math.abs(sum - 1)).toBeLessThan(1e-9 * size * (y.length / per));
            }
          },
        );
        validOrRangeError(
          () => cascadeIterate(m, J),
          ({ x, y }) => expect(x.length === y.length && allFinite(y)).toBe(true),
        );
        validOrRangeError(
          () => integerValues(m),
          (v) => {
            expect(allFinite(v)).toBe(true);
            // Relative to the values' size, as above: a near-singular mask gives φ(k) of 1e11 whose sum is 1 only to rounding.
            const size = Math.max(1, ...Array.from(v, Math.abs));
            expect(Math.abs(v.reduce((s, t) => s + t, 0) - 1)).toBeLessThan(1e-9 * size * v.length);
          },
        );
      }),
      { numRuns: 600 },
    );
  });

  it('maskInfo(mask)', () => {
    fc.assert(
      fc.property(mask, (m) =>
        validOrRangeError(
          () => maskInfo(m),
          (info) => {
            expect(Number.isInteger(info.smoothness) && info.smoothness >= -1).toBe(true);
            expect(info.support[0]).toBeLessThanOrEqual(info.support[1]);
            expect(info.support[1]).toBeLessThanOrEqual(info.supportLength);
            expect(info.converges === true).toBe(info.smoothness >= 0);
            expect(info.test.length).toBeGreaterThan(10);
          },
        ),
      ),
      { numRuns: 400 },
    );
  });

  it('operatorValues(f, mask, level, [a, b]) and openCurveEPI(points, mask, level)', () => {
    fc.assert(
      fc.property(mask, level, points, fc.double({ min: -5, max: 5, noNaN: true }), (m, J, p, a) => {
        validOrRangeError(
          () => operatorValues(Math.sin, m, J, [a, a + 2]),
          ({ x, y }) => expect(x.length === y.length && allFinite(y)).toBe(true),
        );
        validOrRangeError(
          () => openCurveEPI(p, m, J),
          (curve) => {
            expect(allFinite(curve)).toBe(true);
            const n = p.length / 2;
            const size = Math.max(1, ...Array.from(p, Math.abs));
            expect(Math.abs(curve[0]! - p[0]!) / size).toBeLessThan(1e-9);
            expect(Math.abs(curve[curve.length - 1]! - p[2 * n - 1]!) / size).toBeLessThan(1e-9);
          },
        );
      }),
      { numRuns: 600 },
    );
  });

  it('customMask(coefficients, M)', () => {
    fc.assert(
      fc.property(fc.array(anyCoefficient, { maxLength: 10 }), anyDilation, (a, M) =>
        validOrRangeError(
          () => customMask(a, M),
          (m) => {
            expect(m.dilation).toBe(M);
            expect(Array.from(m.coefficients)).toEqual(a);
          },
        ),
      ),
      { numRuns: 1000 },
    );
  });

  afterAll(() => {
    expect(inputs).toBeGreaterThan(5000);
  });
});
