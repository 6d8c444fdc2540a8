import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bsplineMask, subdivideOnce } from '../../../src/core/index';
import { checkFinitePoints } from '../../../src/core/internal/limits';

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
});
