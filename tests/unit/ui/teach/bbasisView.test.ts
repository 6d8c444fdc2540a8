import { describe, expect, it } from 'vitest';
import { nonNegativeText } from '../../../../src/ui/teach/bbasisView';

describe('nonNegativeText', () => {
  it('calls a smallest value of −6.9·10⁻¹⁶ rounding, so "yes" is never followed by a negative number as if it were one', () => {
    expect(nonNegativeText(-6.9e-16)).toBe('Non-negative: yes, up to rounding (the smallest value, −6.9 × 10⁻¹⁶, is within the 1 × 10⁻⁹ tolerance of 0).');
    expect(nonNegativeText(0)).toBe('Non-negative: yes (smallest value 0).');
    expect(nonNegativeText(-0.02)).toBe('Non-negative: no (the smallest value is −0.02).');
  });
});
