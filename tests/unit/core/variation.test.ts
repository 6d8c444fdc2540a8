import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { differenceSignChanges, differences, signChanges } from '../../../src/core/variation';

describe('differences(values, order)', () => {
  it('the second differences of k² are all 2, and of a line all 0', () => {
    expect(Array.from(differences([0, 1, 4, 9, 16], 2))).toEqual([2, 2, 2]);
    expect(Array.from(differences([3, 5, 7, 9], 2))).toEqual([0, 0]);
    expect(Array.from(differences([1, 2], 0))).toEqual([1, 2]);
    expect(differences([1], 2).length).toBe(0);
  });

  it('Δ^n of a degree-n polynomial in k is n! times its leading coefficient', () => {
    fc.assert(fc.property(fc.integer({ min: 1, max: 5 }), fc.integer({ min: -5, max: 5 }), (n, c) => {
      const values = Array.from({ length: 10 }, (_, k) => c * k ** n + 3 * k);
      const factorial = [1, 1, 2, 6, 24, 120][n]!;
      for (const d of differences(values, n)) expect(d).toBe(n === 1 ? c + 3 : c * factorial);
    }));
  });

  it('does not mutate its input', () => {
    const input = new Float64Array([1, 4, 2]);
    differences(input, 2);
    expect(Array.from(input)).toEqual([1, 4, 2]);
  });

  it('refuses a negative or fractional order', () => {
    expect(() => differences([1, 2], -1)).toThrow(new RangeError('order must be an integer ≥ 0, got -1.'));
    expect(() => differences([1, 2], 1.5)).toThrow(RangeError);
  });
});

describe('signChanges(values, tolerance)', () => {
  it('counts strict changes and skips zeros', () => {
    expect(signChanges([1, -1, 1])).toBe(2);
    expect(signChanges([1, 0, 0, 2])).toBe(0);
    expect(signChanges([1, 0, -2, 0, 3])).toBe(2);
    expect(signChanges([])).toBe(0);
    expect(signChanges([0, 0])).toBe(0);
  });

  it('entries within the tolerance count as zero', () => {
    expect(signChanges([1, -1e-12, 1], 1e-9)).toBe(0);
    expect(signChanges([1, -1e-12, 1], 0)).toBe(2);
  });

  it('refuses NaN values and a negative tolerance', () => {
    expect(() => signChanges([1, NaN])).toThrow(new RangeError('values must not contain NaN; values[1] is NaN.'));
    expect(() => signChanges([1], -1)).toThrow(RangeError);
  });

  it('is at most length − 1, and the same for the negated sequence', () => {
    fc.assert(fc.property(fc.array(fc.integer({ min: -3, max: 3 }), { maxLength: 30 }), (values) => {
      const count = signChanges(values);
      expect(count).toBeLessThanOrEqual(Math.max(0, values.length - 1));
      expect(signChanges(values.map((v) => -v))).toBe(count);
    }));
  });
});

describe('differenceSignChanges(values)', () => {
  it('a monotone convex sequence has no changes; a hump turns once in Δ and not in Δ²', () => {
    expect(differenceSignChanges(Array.from({ length: 20 }, (_, k) => Math.exp(k / 5)))).toEqual({ first: 0, second: 0 });
    expect(differenceSignChanges(Array.from({ length: 21 }, (_, k) => 100 - (k - 10) ** 2))).toEqual({ first: 1, second: 0 });
  });

  it('the samples of sin over two periods turn four times in Δ and four in Δ²', () => {
    const values = Array.from({ length: 401 }, (_, k) => Math.sin(0.1 + (4 * Math.PI * k) / 400));
    expect(differenceSignChanges(values)).toEqual({ first: 4, second: 4 });
  });

  it('rounding noise in a line does not count as a change of convexity', () => {
    const line = Array.from({ length: 200 }, (_, k) => 0.1 * k + 1e-15 * Math.sin(k * 7));
    expect(differenceSignChanges(line)).toEqual({ first: 0, second: 0 });
  });
});
