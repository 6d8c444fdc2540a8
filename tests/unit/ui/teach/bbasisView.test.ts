import { describe, expect, it } from 'vitest';
import { activateLocale } from '../../../../src/i18n/locales';
import { bbasisRefusal, nonNegativeText } from '../../../../src/ui/teach/bbasisView';

describe('nonNegativeText', () => {
  it('calls a smallest value of −6.9·10⁻¹⁶ rounding, so "yes" is never followed by a negative number as if it were one', () => {
    expect(nonNegativeText(-6.9e-16)).toBe('Non-negative: yes, up to rounding (the smallest value, −6.9 × 10⁻¹⁶, is within the 1 × 10⁻⁹ tolerance of 0).');
    expect(nonNegativeText(0)).toBe('Non-negative: yes (smallest value 0).');
    expect(nonNegativeText(-0.02)).toBe('Non-negative: no (the smallest value is −0.02).');
  });
});

describe('bbasisRefusal', () => {
  const refusal = 'mask end coefficients a_0 and a_K must be nonzero for the B-basis: otherwise a start function vanishes on [α, β].';

  it("keeps the core's own words in English, and says the refusal by its kind in Italian", async () => {
    await activateLocale('en');
    expect(bbasisRefusal(refusal)).toBe(refusal);
    await activateLocale('it');
    try {
      expect(bbasisRefusal(refusal)).toBe('i coefficienti estremi a_0 e a_K della maschera devono essere non nulli per la B-base');
    } finally {
      await activateLocale('en');
    }
  });
});
