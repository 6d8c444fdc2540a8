import { describe, expect, it } from 'vitest';
import { CORE_ENGLISH, englishText, message, pitolliMask, maskInfo } from '../../../../src/core/index';
import reasons from '../../../../src/i18n/en/reasons';
import it_ from '../../../../src/i18n/it/index';
import { say, sayClauses, useCatalog } from '../../../../src/i18n/catalog';

describe('the core’s messages', () => {
  it('have the same English in the catalog as in the package', () => {
    expect(reasons).toEqual(CORE_ENGLISH);
  });

  it('are said in English by the package and in the page’s language by say()', () => {
    const ref = message('reason.tp.pitolliFirst', { h: 0.25 });
    expect(englishText(ref)).toBe('0 ≤ h = 0.25 ≤ 1: the first paper proves φ totally positive (its refs. [10], [12]).');
    useCatalog('it', it_);
    try {
      expect(say(ref)).toBe('0 ≤ h = 0,25 ≤ 1: il primo articolo dimostra φ totalmente positiva (sue bibl. [10], [12]).');
      const info = maskInfo(pitolliMask(0.5, 2, 3));
      expect(sayClauses(info.testMessage!)).toMatch(/^φ è C¹: lo schema delle differenze divise di ordine 1 è contrattivo, ‖S\^1‖∞ = 0,6667 < 1; non C²: il simbolo ha solo 2 fattori/);
    } finally {
      useCatalog('en', {});
    }
  });

  it('give the package the English text it always gave', () => {
    const info = maskInfo(pitolliMask(0.5, 2, 3));
    expect(info.totalPositivity.reason).toBe('0 ≤ h = 0.5 ≤ 1: the first paper proves φ totally positive (its refs. [10], [12]).');
    expect(info.test).toBe('φ is C¹: the divided-difference scheme of order 1 is contractive, ‖S^1‖∞ = 0.6667 < 1; not C²: the symbol has only 2 factors (1 + z + … + z^(M−1)).');
    expect(maskInfo(pitolliMask(-0.25, 2, 3)).totalPositivity.reason).toBe('h = −0.25 is outside [0, 1], the range the first paper proves for M = 3.');
    // One factor: the singular form.
    expect(maskInfo(pitolliMask(0.5, 2, 2)).test).toMatch(/the symbol has only 1 factor \(/);
  });
});
