import { describe, expect, it } from 'vitest';
import { englishList, englishNumber } from '../../../src/i18n/englishIntl';

// Intl is the reference: the formatter stands in for Intl.NumberFormat('en', { maximumFractionDigits }).
const formats = new Map<number, Intl.NumberFormat>();
const intl = (value: number, digits: number): string => {
  if (!formats.has(digits)) formats.set(digits, new Intl.NumberFormat('en', { maximumFractionDigits: digits }));
  return formats.get(digits)!.format(value);
};

/** A seeded generator (mulberry32), so that a failure is repeatable. */
function random(seed: number): () => number {
  let a = seed;
  return () => {
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

describe('englishNumber', () => {
  it('writes the special values, signs and zeros as Intl does', () => {
    for (const value of [0, -0, NaN, Infinity, -Infinity, -0.00001, 0.00001, 5e-324, -5e-324, Number.MAX_VALUE, -Number.MAX_VALUE]) {
      for (const digits of [0, 4, 12]) expect(englishNumber(value, digits), `${value} to ${digits}`).toBe(intl(value, digits));
    }
    expect(englishNumber(-0.00001, 4)).toBe('-0');
    expect(englishNumber(1234567.891, 2)).toBe('1,234,567.89');
  });

  it('rounds half away from zero on the shortest decimal of the double, carrying into the integer part', () => {
    const cases: [number, number, string][] = [
      [1.00005, 4, '1.0001'],
      [-2.5, 0, '-3'],
      [999.99995, 4, '1,000'],
      [0.30000000000000004, 12, '0.3'],
      [9.5, 0, '10'],
      [0.95, 1, '1'],
      [0.05, 1, '0.1'],
      [0.04999, 1, '0'],
      [1e21, 4, '1,000,000,000,000,000,000,000'],
      [1.5e-7, 4, '0'],
      [1.5e-7, 7, '0.0000002'],
    ];
    for (const [value, digits, text] of cases) {
      expect(englishNumber(value, digits), `${value} to ${digits}`).toBe(text);
      expect(intl(value, digits), `Intl: ${value} to ${digits}`).toBe(text);
    }
  });

  it('agrees with Intl on random numbers of every magnitude, at every precision the page uses', () => {
    const next = random(22);
    for (let i = 0; i < 20000; i++) {
      const magnitude = Math.round(next() * 44) - 22;
      let value = (next() - 0.5) * 2 * 10 ** magnitude;
      // Values on a rounding tie, and short decimals, as sliders and fields make them.
      if (i % 4 === 1) value = Math.round(value * 1e4) / 1e4 + 5e-5 * Math.sign(value);
      if (i % 4 === 2) value = Math.round(value * 100) / 100;
      const digits = [0, 1, 2, 3, 4, 6, 12][i % 7]!;
      expect(englishNumber(value, digits), `${value} to ${digits}`).toBe(intl(value, digits));
    }
  });
});

describe('englishList', () => {
  it('joins as Intl.ListFormat does in English', () => {
    const intlList = new Intl.ListFormat('en', { type: 'conjunction' });
    for (const items of [[], ['a'], ['a', 'b'], ['a', 'b', 'c'], ['one, two', 'three', 'four', 'five and six']]) {
      expect(englishList(items)).toBe(intlList.format(items));
    }
    expect(englishList(['φ', 'the mask', 'the curve'])).toBe('φ, the mask, and the curve');
  });
});
