import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bsplineMask, pitolliMask, subdivideOnce } from '../../../../src/core/index';
import { checkFinitePoints } from '../../../../src/core/internal/limits';

const chaikin = bsplineMask(2, 2);
const coordinates = (max: number) => fc.array(fc.double({ min: -max, max, noNaN: true }), { minLength: 2, maxLength: 41 });

describe('checkFinitePoints', () => {
  it('bounds max |v| from above for any finite values, the huge ones whose squares overflow included', () => {
    fc.assert(fc.property(coordinates(1.7e308), (values) => {
      const points = Float64Array.from(values);
      const largest = Math.max(...values.map(Math.abs));
      expect(checkFinitePoints(points)).toBeGreaterThanOrEqual(largest);
    }));
  });

  it('names the first entry that is NaN or ±∞, wherever it is and whatever the other values are', () => {
    const bad = fc.constantFrom(Number.NaN, Infinity, -Infinity);
    fc.assert(fc.property(coordinates(1e200), fc.nat(), bad, (values, at, value) => {
      const points = Float64Array.from(values);
      const i = at % points.length;
      points[i] = value;
      expect(() => checkFinitePoints(points)).toThrow(new RangeError(`points must be finite numbers; entry ${i} is ${value}.`));
    }));
  });
});

describe('subdivideOnce', () => {
  it('refuses a polygon with a non-finite entry, naming it, before it writes into out', () => {
    const points = Float64Array.of(0, 0, 1, 0, 1, Number.NaN, 0, 1);
    const out = new Float64Array(16).fill(7);
    expect(() => subdivideOnce(points, chaikin, { closed: true, out })).toThrow(/entry 5 is NaN/);
    expect([...out]).toEqual(new Array(16).fill(7));
  });

  it('subdivides points near the largest doubles exactly as small ones scaled by a power of two', () => {
    const unit = Float64Array.of(1, 1, -1, 1, -1, -1, 1, -0.5);
    const scale = 2 ** 1022;
    const step = subdivideOnce(unit.map((v) => v * scale), chaikin, { closed: true });
    expect([...step]).toEqual([...subdivideOnce(unit, chaikin, { closed: true })].map((v) => v * scale));
  });

  const masks = fc.constantFrom(chaikin, bsplineMask(2, 3), pitolliMask(0.5, 6, 3), bsplineMask(9, 2));

  it('names a NaN or ±∞ entry wherever it is in a long polygon, and leaves out as it was', () => {
    const bad = fc.constantFrom(Number.NaN, Infinity, -Infinity);
    fc.assert(fc.property(masks, fc.integer({ min: 1, max: 300 }), fc.boolean(), fc.nat(), bad, (mask, n, closed, at, value) => {
      const points = Float64Array.from({ length: 2 * n }, (_, k) => Math.sin(k));
      const i = at % points.length;
      points[i] = value;
      const length = subdivideOnce(new Float64Array(2 * n), mask, { closed }).length;
      const out = new Float64Array(length).fill(7);
      expect(() => subdivideOnce(points, mask, { closed, out })).toThrow(new RangeError(`points must be finite numbers; entry ${i} is ${value}.`));
      expect(out.every((v) => v === 7)).toBe(true);
    }), { numRuns: 200 });
  });

  it('returns only finite values, or refuses with the overflow message, for points up to the largest doubles', () => {
    const largest = 1.7976931348623157e308;
    const huge = fc.oneof(fc.double({ min: -largest, max: largest, noNaN: true }), fc.constantFrom(largest, -largest, largest / 2, -largest / 2));
    // The four-point scheme's negative taps make ±largest, alternating, overflow.
    const fourPoint = { coefficients: Float64Array.of(-1 / 16, 0, 9 / 16, 1, 9 / 16, 0, -1 / 16), dilation: 2 };
    const anyMask = fc.oneof(masks, fc.constant(fourPoint));
    fc.assert(fc.property(anyMask, fc.array(huge, { minLength: 2, maxLength: 200 }), fc.boolean(), (mask, values, closed) => {
      const points = Float64Array.from(values.length % 2 === 0 ? values : values.slice(1));
      let result: Float64Array;
      try {
        result = subdivideOnce(points, mask, { closed });
      } catch (error) {
        expect(String(error)).toMatch(/subdivideOnce overflows: its values pass ±1.8e308/);
        return;
      }
      expect(result.every(Number.isFinite)).toBe(true);
    }), { numRuns: 200 });
  });
});
