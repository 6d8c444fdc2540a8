import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { designFileStem, exportFileName, slug } from '../../../../src/ui/toolbar/fileName';

describe('slug', () => {
  it('lower-cases words and joins them with single hyphens', () => {
    expect(slug('  My Best   Curve!! ')).toBe('my-best-curve');
  });

  it('drops accents and path separators', () => {
    expect(slug('Pitolli é/../h=0.5')).toBe('pitolli-e-..-h-0.5');
  });

  it('is "design" for text with nothing usable', () => {
    expect(slug('')).toBe('design');
    expect(slug('φ∑ ---')).toBe('design');
  });

  it('only ever holds a-z, 0-9, ".", "_" and "-", at most 60 characters, not starting or ending with "-" or "."', () => {
    fc.assert(
      fc.property(fc.string({ maxLength: 200 }), (text) => {
        const s = slug(text);
        expect(s).toMatch(/^[a-z0-9_]([a-z0-9._-]*[a-z0-9_])?$/);
        expect(s.length).toBeLessThanOrEqual(60);
      }),
    );
  });
});

describe('designFileStem', () => {
  it('names the scheme and its parameters in the papers\' letters', () => {
    expect(designFileStem({ family: 'pitolli', h: 0.5, N: 2, M: 3 })).toBe('ripplet-pitolli-h0.5-N2-M3');
    expect(designFileStem({ family: 'bspline', N: 2, M: 2 })).toBe('ripplet-bspline-N2-M2');
    expect(designFileStem({ family: 'gpp', m: 3, h: 4 })).toBe('ripplet-gpp-m3-h4');
    expect(designFileStem({ family: 'gpp', m: 4, h: 3.5, l: -1 })).toBe('ripplet-gpp-m4-h3.5-l-1');
  });

  it('writes −0 as 0', () => {
    expect(designFileStem({ family: 'pitolli', h: -0, N: 2, M: 2 })).toBe('ripplet-pitolli-h0-N2-M2');
  });
});

describe('exportFileName', () => {
  it('adds the extension to the stem', () => {
    expect(exportFileName({ family: 'bspline', N: 3, M: 2 }, 'svg')).toBe('ripplet-bspline-N3-M2.svg');
    expect(exportFileName({ family: 'bspline', N: 3, M: 2 }, 'png')).toBe('ripplet-bspline-N3-M2.png');
  });
});
