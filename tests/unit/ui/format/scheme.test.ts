import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { gppMask, pitolliMask } from '../../../../src/core';
import { equivalentSchemeText, gppHOfPitolli, pitolliHOfGpp } from '../../../../src/ui/format/equivalentScheme';
import { SCHEME_CHOICES, schemeName, schemeParamsText } from '../../../../src/ui/format/scheme';

describe('the GPP ↔ Pitolli equivalence', () => {
  it('pitolliHOfGpp(3, 4) is 1/2 and pitolliHOfGpp(m, m) is 1 (the B-spline)', () => {
    expect(pitolliHOfGpp(3, 4)).toBe(0.5);
    expect(pitolliHOfGpp(5, 5)).toBe(1);
    expect(gppHOfPitolli(3, 0.5)).toBe(4);
    expect(gppHOfPitolli(4, 1)).toBe(4);
  });

  it('the GPP (m, h) mask equals the Pitolli mask with N = m, M = 2, h_P = pitolliHOfGpp(m, h)', () => {
    fc.assert(
      fc.property(fc.integer({ min: 2, max: 9 }), fc.double({ min: 0.01, max: 6, noNaN: true }), (m, excess) => {
        const h = m - 1 + excess;
        const gpp = gppMask(m, h).coefficients;
        const pitolli = pitolliMask(pitolliHOfGpp(m, h), m, 2).coefficients;
        expect(pitolli.length).toBe(gpp.length);
        gpp.forEach((a, k) => expect(pitolli[k]).toBeCloseTo(a, 12));
      }),
    );
  });

  it('gppHOfPitolli inverts pitolliHOfGpp on the range h > m − 1', () => {
    fc.assert(
      fc.property(fc.integer({ min: 2, max: 9 }), fc.double({ min: 0.01, max: 20, noNaN: true }), (m, excess) => {
        const h = m - 1 + excess;
        const hP = pitolliHOfGpp(m, h);
        expect(hP).toBeGreaterThan(0);
        expect(hP).toBeLessThan(2);
        expect(gppHOfPitolli(m, hP)).toBeCloseTo(h, 9);
      }),
    );
  });

  it('equivalentSchemeText names the twin for GPP (m, h) and dyadic Pitolli with 0 < h < 2 only', () => {
    expect(equivalentSchemeText({ family: 'gpp', m: 3, h: 4 })).toMatch(/^Pitolli h = 0\.5, N = 3, M = 2/);
    expect(equivalentSchemeText({ family: 'pitolli', h: 0.5, N: 3, M: 2 })).toMatch(/^GPP \(m, h\) with m = 3, h = 4 /);
    expect(equivalentSchemeText({ family: 'pitolli', h: 0, N: 3, M: 2 })).toBeNull();
    expect(equivalentSchemeText({ family: 'pitolli', h: 0.5, N: 3, M: 3 })).toBeNull();
    expect(equivalentSchemeText({ family: 'gpp', m: 5, h: 6, l: 2 })).toBeNull();
    expect(equivalentSchemeText({ family: 'bspline', N: 3, M: 2 })).toBeNull();
  });
});

describe('scheme text', () => {
  it('the Scheme choices are B-spline, Pitolli, GPP (m, h), GPP (m, h, l) and Custom mask, in that order', () => {
    expect(SCHEME_CHOICES.map((c) => [c.value, c.label])).toEqual([
      ['bspline', 'B-spline'],
      ['pitolli', 'Pitolli h-family'],
      ['gpp', 'GPP (m, h)'],
      ['gpp-l', 'GPP (m, h, l)'],
      ['custom', 'Custom mask'],
    ]);
  });

  it('schemeParamsText lists the parameters in the papers’ order', () => {
    expect(schemeParamsText({ family: 'pitolli', h: 0.25, N: 3, M: 2 })).toBe('h = 0.25, N = 3, M = 2');
    expect(schemeParamsText({ family: 'bspline', N: 2, M: 3 })).toBe('N = 2, M = 3');
    expect(schemeParamsText({ family: 'gpp', m: 5, h: 6.5, l: 2 })).toBe('m = 5, h = 6.5, l = 2');
    expect(schemeName({ family: 'gpp', m: 5, h: 6.5, l: 2 })).toBe('GPP (m, h, l)');
    expect(schemeName({ family: 'gpp', m: 5, h: 6.5 })).toBe('GPP (m, h)');
  });
});
