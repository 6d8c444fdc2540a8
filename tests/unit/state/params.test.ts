import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { makeMask } from '../../../src/schemes/index';
import { choiceOf, paramSpecs, parseParamInput, schemeError, schemeForChoice } from '../../../src/state/params';
import { gppBound, gppMinimumH } from '../../../src/schemes/index';
import type { Scheme, SchemeChoice } from '../../../src/state/types';
import { schemeArb } from './arbitraries';

const pitolli: Scheme = { family: 'pitolli', h: 0.5, N: 2, M: 3 };
const names = (scheme: Scheme) => paramSpecs(scheme).map((s) => s.name);

describe('paramSpecs', () => {
  it('lists each family’s parameters in display order', () => {
    expect(names({ family: 'bspline', N: 3, M: 2 })).toEqual(['N', 'M']);
    expect(names(pitolli)).toEqual(['h', 'N', 'M']);
    expect(names({ family: 'gpp', m: 3, h: 4 })).toEqual(['m', 'h']);
    expect(names({ family: 'gpp', m: 4, h: 4, l: 2 })).toEqual(['m', 'h', 'l']);
  });

  it('gives the Pitolli ranges and notes of the papers', () => {
    const [h, N, M] = paramSpecs(pitolli);
    expect(h).toMatchObject({ min: -0.5, max: 2, step: 0.01, integer: false, note: 'proven totally positive for 0 ≤ h ≤ 1 (M = 2: 0 < h < 2, via GPP)' });
    expect(N).toMatchObject({ min: 2, max: 12, step: 1, integer: true });
    expect(M).toMatchObject({ min: 2, max: 3, integer: true, note: 'M = 2 or 3 only' });
  });

  it('starts GPP h at the first 0.01 step strictly above m − 1 and ends it at m + 3', () => {
    const h = paramSpecs({ family: 'gpp', m: 3, h: 4 })[1]!;
    expect(h).toMatchObject({ min: 2.01, max: 6, above: 2, note: 'h > m − 1' });
  });

  it('starts GPP (m, h, l) h just above m − 2 + log2(1 + 2^(l−1)), where makeMask accepts it', () => {
    fc.assert(
      fc.property(fc.integer({ min: 4, max: 10 }), fc.integer({ min: -20, max: 60 }), (m, tenths) => {
        const l = tenths / 10;
        const bound = m - 2 + Math.log2(1 + 2 ** (l - 1));
        const min = gppMinimumH(m, l);
        expect(min).toBeGreaterThan(bound);
        expect(min - 0.01).toBeLessThanOrEqual(bound + 1e-12);
        expect(() => makeMask({ family: 'gpp', m, h: min, l })).not.toThrow();
      }),
    );
  });
});

describe('parseParamInput', () => {
  const error = (name: 'h' | 'N' | 'M' | 'm' | 'l', text: string, scheme: Scheme = pitolli) => {
    const result = parseParamInput(scheme, name, text);
    return result.ok ? `ok ${result.value}` : result.error;
  };

  it('reads numbers, with spaces and a typographic minus', () => {
    expect(parseParamInput(pitolli, 'h', ' 0.25 ')).toEqual({ ok: true, value: 0.25 });
    expect(parseParamInput(pitolli, 'h', '−0.5')).toEqual({ ok: true, value: -0.5 });
    expect(parseParamInput(pitolli, 'N', '12')).toEqual({ ok: true, value: 12 });
  });

  it('names the parameter and its range for every kind of bad input', () => {
    expect(error('N', '')).toBe('N must be a whole number from 2 to 12; the box is empty');
    expect(error('N', 'abc')).toBe("N must be a whole number from 2 to 12; 'abc' is not a number");
    expect(error('N', '2.5')).toBe('N must be a whole number from 2 to 12; 2.5 is not whole');
    expect(error('N', '13')).toBe('N must be a whole number from 2 to 12; 13 is too large');
    expect(error('M', '1')).toBe('M must be a whole number from 2 to 3; 1 is too small');
    expect(error('h', 'NaN')).toBe('h must be a number from -0.5 to 2; NaN is not a number');
    expect(error('h', 'Infinity')).toBe('h must be a number from -0.5 to 2; Infinity is not finite');
    expect(error('h', '1e309')).toBe('h must be a number from -0.5 to 2; Infinity is not finite');
    expect(error('h', '0x10')).toBe("h must be a number from -0.5 to 2; '0x10' is not a number");
    expect(error('m', '3.5', { family: 'gpp', m: 3, h: 4 })).toBe('m must be a whole number from 2 to 10; 3.5 is not whole');
    expect(error('h', '2', { family: 'gpp', m: 3, h: 4 })).toBe('h must be a number greater than 2 and at most 6; 2 is too small');
    expect(error('l', '1', pitolli)).toBe('the pitolli scheme has no parameter l');
  });
});

describe('schemeForChoice', () => {
  it('turns Pitolli M = 2 into the same GPP mask, h = m − log2(h_P), and back', () => {
    const p: Scheme = { family: 'pitolli', h: 0.3, N: 4, M: 2 };
    const g = schemeForChoice(p, 'gpp');
    expect(g).toMatchObject({ family: 'gpp', m: 4 });
    expect(g.family === 'gpp' && g.h).toBeCloseTo(4 - Math.log2(0.3), 10);
    const a = makeMask(p).coefficients;
    const b = makeMask(g).coefficients;
    for (let k = 0; k < a.length; k++) expect(b[k]).toBeCloseTo(a[k]!, 10);
    expect(schemeForChoice(g, 'pitolli')).toEqual(p);
  });

  it('maps GPP (3, 4), the mask [1, 8, 14, 8, 1]/16, to Pitolli h_P = 1/2', () => {
    expect(schemeForChoice({ family: 'gpp', m: 3, h: 4 }, 'pitolli')).toEqual({ family: 'pitolli', h: 0.5, N: 3, M: 2 });
  });

  it('always gives a valid scheme of the chosen kind', () => {
    const choices: SchemeChoice[] = ['bspline', 'pitolli', 'gpp', 'gpp-l'];
    fc.assert(
      fc.property(schemeArb, fc.constantFrom(...choices), (scheme, choice) => {
        const next = schemeForChoice(scheme, choice);
        expect(choiceOf(next)).toBe(choice);
        expect(schemeError(next)).toBeNull();
      }),
    );
  });

  it('returns the scheme itself when its kind is chosen again', () => {
    expect(schemeForChoice(pitolli, 'pitolli')).toBe(pitolli);
  });
});

describe('schemeError', () => {
  it('accepts every scheme the sliders can reach', () => {
    fc.assert(fc.property(schemeArb, (scheme) => schemeError(scheme) === null));
  });

  it('reports makeMask’s message for an h at the GPP bound, and ranges before building huge masks', () => {
    expect(schemeError({ family: 'gpp', m: 3, h: gppBound(3) })).toMatch(/^h must be greater than m − 1 = 2/);
    expect(schemeError({ family: 'bspline', N: 1e9, M: 2 })).toBe('N must be a whole number from 0 to 12; 1000000000 is too large');
  });
});
