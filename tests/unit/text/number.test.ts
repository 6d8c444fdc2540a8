import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { formatMs, formatNumber, inputValueText, subscript, superscript } from '../../../src/text/number';

describe('formatNumber', () => {
  it('formatNumber(value, 4) rounds to four significant digits and drops trailing zeros', () => {
    expect(formatNumber(Math.PI)).toBe('3.142');
    expect(formatNumber(2 / 3)).toBe('0.6667');
    expect(formatNumber(0.5)).toBe('0.5');
    expect(formatNumber(12345.678)).toBe('12350');
    expect(formatNumber(9.99996)).toBe('10');
    expect(formatNumber(1)).toBe('1');
  });

  it('formatNumber writes negatives with a true minus sign and −0 as 0', () => {
    expect(formatNumber(-0.25)).toBe('−0.25');
    expect(formatNumber(-0)).toBe('0');
  });

  it('formatNumber writes very small and very large magnitudes as m × 10ⁿ', () => {
    expect(formatNumber(1.5e-7)).toBe('1.5 × 10⁻⁷');
    expect(formatNumber(-2.5e8, 3)).toBe('−2.5 × 10⁸');
    expect(formatNumber(0.001234)).toBe('0.001234');
  });

  it('formatNumber names the non-finite values', () => {
    expect(formatNumber(Number.NaN)).toBe('NaN');
    expect(formatNumber(Number.POSITIVE_INFINITY)).toBe('∞');
    expect(formatNumber(Number.NEGATIVE_INFINITY)).toBe('−∞');
  });

  it('formatNumber of a moderate number reads back within half a unit in the fourth digit', () => {
    fc.assert(
      fc.property(fc.double({ min: 1e-3, max: 1e5, noNaN: true }), (x) => {
        const back = Number(formatNumber(x));
        expect(Math.abs(back - x)).toBeLessThanOrEqual(x * 5e-4);
      }),
    );
  });
});

describe('superscript', () => {
  it('superscript writes signed integers in superscript digits', () => {
    expect(superscript(2)).toBe('²');
    expect(superscript(-12)).toBe('⁻¹²');
    expect(superscript(0)).toBe('⁰');
  });
});

describe('subscript', () => {
  it('subscript writes coefficient indices in subscript digits', () => {
    expect(subscript(0)).toBe('₀');
    expect(subscript(17)).toBe('₁₇');
  });
});

describe('inputValueText', () => {
  it('inputValueText removes floating-point noise and keeps short values as they are', () => {
    expect(inputValueText(0.1 + 0.2)).toBe('0.3');
    expect(inputValueText(2.5)).toBe('2.5');
    expect(inputValueText(7)).toBe('7');
    expect(inputValueText(Number.NaN)).toBe('');
  });
});

describe('formatMs', () => {
  it('formatMs shows one decimal below 100 ms, none above, two digits below 1 ms', () => {
    expect(formatMs(3.14159)).toBe('3.1 ms');
    expect(formatMs(250.4)).toBe('250 ms');
    expect(formatMs(0.123)).toBe('0.12 ms');
    expect(formatMs(-1)).toBe('—');
  });
});
