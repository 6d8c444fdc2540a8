import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { exp2 } from '../../../../src/core/internal/exp2';

const ulp = (x: number): number => 2 ** (Math.floor(Math.log2(Math.abs(x))) - 52);

describe('exp2(x)', () => {
  it('is exact at integers, where 2^x is a power of two', () => {
    for (let n = -1074; n <= 1023; n += 7) expect(exp2(n)).toBe(2 ** n);
    expect(exp2(0)).toBe(1);
    expect(exp2(-3)).toBe(0.125);
  });

  it('gives the correctly rounded √2 at one half and its multiples', () => {
    expect(exp2(0.5)).toBe(Math.SQRT2);
    expect(exp2(-0.5)).toBe(Math.SQRT1_2);
    expect(exp2(4.5)).toBe(16 * Math.SQRT2);
  });

  it('is within two ulps of 2^x over the range the masks use', () => {
    fc.assert(
      fc.property(fc.double({ min: -60, max: 60, noNaN: true }), (x) => {
        const exact = 2 ** x;
        expect(Math.abs(exp2(x) - exact)).toBeLessThanOrEqual(2 * ulp(exact));
      }),
      { numRuns: 5000 },
    );
  });

  it('maps infinities and NaN like Math.pow', () => {
    expect(exp2(Infinity)).toBe(Infinity);
    expect(exp2(-Infinity)).toBe(0);
    expect(exp2(NaN)).toBeNaN();
  });
});
