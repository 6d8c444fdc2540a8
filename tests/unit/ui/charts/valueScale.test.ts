import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { valueScale } from '../../../../src/ui/charts/valueScale';

describe('valueScale', () => {
  it('keeps values of ordinary size as they are', () => {
    const scale = valueScale([Float64Array.of(-2, 0.5, 3)]);
    expect(scale).toMatchObject({ ok: true, exponent: 0, low: -2, high: 3 });
  });

  it('draws 1e-310·x in units of 10^-310, and 1e308·sin x in units of 10^307', () => {
    const tiny = valueScale([Float64Array.of(-3.5e-310, 0, 3.5e-310)]);
    expect(tiny.ok && [tiny.exponent, tiny.low, tiny.high]).toEqual([-310, expect.closeTo(-3.5, 9), expect.closeTo(3.5, 9)]);
    const huge = valueScale([Float64Array.of(-0.9e308, 0.99e308)]);
    expect(huge.ok && [huge.exponent, huge.low, huge.high]).toEqual([307, expect.closeTo(-9, 9), expect.closeTo(9.9, 9)]);
  });

  it('says the range is out of reach when a value overflowed, and when no value is finite', () => {
    expect(valueScale([Float64Array.of(1, Infinity)])).toMatchObject({ ok: false, reason: expect.stringMatching(/out of reach/) });
    expect(valueScale([Float64Array.of(Number.NaN, Number.NaN)])).toEqual({ ok: false, reason: 'f(x) has no finite value on [a, b]' });
  });

  it('gives a finite range of size at most 10 · 10^6 for any finite values (property)', () => {
    fc.assert(
      fc.property(fc.array(fc.double({ noNaN: true, noDefaultInfinity: true }), { minLength: 1, maxLength: 50 }), (values) => {
        const scale = valueScale([Float64Array.from(values)]);
        if (!scale.ok) throw new Error(scale.reason);
        expect(Number.isFinite(scale.low) && Number.isFinite(scale.high) && scale.low <= scale.high).toBe(true);
        expect(Math.max(Math.abs(scale.low), Math.abs(scale.high))).toBeLessThan(1e7);
        expect(Number.isFinite(scale.high - scale.low)).toBe(true);
      }),
      { numRuns: 500 },
    );
  });
});
