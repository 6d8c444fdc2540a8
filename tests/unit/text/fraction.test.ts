import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { fractionText, toFraction } from '../../../src/text/fraction';
import { coefficientLabel, coefficientTitle } from '../../../src/ui/format/coefficient';

const gcd = (a: number, b: number): number => (b === 0 ? Math.abs(a) : gcd(b, a % b));

describe('toFraction', () => {
  it('toFraction(p/q) recovers p/q in lowest terms for every q ≤ 4096', () => {
    fc.assert(
      fc.property(fc.integer({ min: -20000, max: 20000 }), fc.integer({ min: 1, max: 4096 }), (p, q) => {
        const g = gcd(p, q);
        const expected = { numerator: p / g === 0 ? 0 : p / g, denominator: q / g };
        expect(toFraction(p / q)).toEqual(expected);
      }),
    );
  });

  it('toFraction finds the mask fractions 7/9, 15/16 and 1/4', () => {
    expect(toFraction(7 / 9)).toEqual({ numerator: 7, denominator: 9 });
    expect(toFraction(15 / 16)).toEqual({ numerator: 15, denominator: 16 });
    expect(toFraction(0.25)).toEqual({ numerator: 1, denominator: 4 });
    expect(toFraction(-3 / 64)).toEqual({ numerator: -3, denominator: 64 });
    expect(toFraction(3)).toEqual({ numerator: 3, denominator: 1 });
    expect(toFraction(0)).toEqual({ numerator: 0, denominator: 1 });
  });

  it('toFraction accepts a value within 1e-12 of a simple rational and rejects one 1e-9 away', () => {
    expect(toFraction(1 / 3 + 5e-13)).toEqual({ numerator: 1, denominator: 3 });
    expect(toFraction(1 / 3 + 1e-9)).toBeNull();
  });

  it('toFraction returns null for irrationals and for denominators above 4096', () => {
    expect(toFraction(Math.SQRT2)).toBeNull();
    expect(toFraction(Math.PI)).toBeNull();
    expect(toFraction(1 / 4099)).toBeNull();
    expect(toFraction(2 ** -13)).toBeNull();
    expect(toFraction(Number.NaN)).toBeNull();
    expect(toFraction(Number.POSITIVE_INFINITY)).toBeNull();
  });

  it('a returned fraction is always within the tolerance and its denominator within the cap', () => {
    fc.assert(
      fc.property(fc.double({ min: -100, max: 100, noNaN: true }), (x) => {
        const f = toFraction(x);
        if (f !== null) {
          expect(f.denominator).toBeGreaterThanOrEqual(1);
          expect(f.denominator).toBeLessThanOrEqual(4096);
          expect(Math.abs(x - f.numerator / f.denominator)).toBeLessThanOrEqual(1e-12);
        }
      }),
    );
  });
});

describe('fractionText', () => {
  it('fractionText writes p/q, drops the denominator 1 and uses a true minus sign', () => {
    expect(fractionText({ numerator: 7, denominator: 9 })).toBe('7/9');
    expect(fractionText({ numerator: -1, denominator: 16 })).toBe('−1/16');
    expect(fractionText({ numerator: 2, denominator: 1 })).toBe('2');
  });
});

describe('coefficient labels', () => {
  it('coefficientTitle(k, a) is "ak = " followed by String(a), which reads back exactly', () => {
    expect(coefficientTitle(3, 0.75)).toBe('a3 = 0.75');
    expect(coefficientTitle(0, 1 / 3)).toBe('a0 = 0.3333333333333333');
    fc.assert(
      fc.property(fc.nat(200), fc.double({ noNaN: true, noDefaultInfinity: true }), (k, a) => {
        const title = coefficientTitle(k, a);
        const [name, text] = title.split(' = ');
        expect(name).toBe(`a${k}`);
        // === rather than Object.is: String(−0) is "0", which compares equal to the core's −0.
        expect(Number(text) === a).toBe(true);
      }),
    );
  });

  it('coefficientLabel shows Chaikin and the GPP (3, 4) mask as fractions', () => {
    expect([1, 3, 3, 1].map((n) => coefficientLabel(n / 4))).toEqual(['1/4', '3/4', '3/4', '1/4']);
    expect([1, 8, 14, 8, 1].map((n) => coefficientLabel(n / 16))).toEqual(['1/16', '1/2', '7/8', '1/2', '1/16']);
  });

  it('coefficientLabel falls back to four significant digits', () => {
    expect(coefficientLabel(Math.SQRT1_2)).toBe('0.7071');
    expect(coefficientLabel(-Math.PI / 10)).toBe('−0.3142');
  });
});
