import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { parseLink } from '../../../src/state/link/link';
import { DEFAULT_VIEW, splitViewOptions, withViewOptions } from '../../../src/state/viewOptions';

const DESIGN = '#family=pitolli&h=0.5&N=2&M=3&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1';

describe('splitViewOptions', () => {
  it('takes present=1 and embed=1 off the link and leaves the rest as it was, in order', () => {
    const split = splitViewOptions(`${DESIGN}&present=1&fig=pitolli-6&embed=1`);
    expect(split.view).toEqual({ present: true, embed: true });
    expect(split.rest).toBe(`${DESIGN}&fig=pitolli-6`);
    expect(split.error).toBeNull();
  });

  it('leaves a link the design reader accepts, where the full link would be refused for its unknown key', () => {
    const full = `${DESIGN}&present=1`;
    expect(parseLink(full).ok).toBe(false);
    expect(parseLink(splitViewOptions(full).rest).ok).toBe(true);
  });

  it('reads present=0 as off, and a link of view keys alone leaves nothing for the design reader', () => {
    expect(splitViewOptions('#present=0&embed=1')).toEqual({ view: { present: false, embed: true }, rest: '', error: null });
    expect(splitViewOptions('')).toEqual({ view: DEFAULT_VIEW, rest: '', error: null });
  });

  it('names a view key with a value other than 1 or 0, and keeps its default', () => {
    const split = splitViewOptions(`${DESIGN}&present=yes`);
    expect(split.view.present).toBe(false);
    expect(split.error).toBe("present must be 1 or 0, got 'yes'");
    expect(split.rest).toBe(DESIGN);
    expect(splitViewOptions('#embed').error).toBe("embed must be 1 or 0, got ''");
  });

  it('reads a percent-encoded key as the key it encodes', () => {
    expect(splitViewOptions('#%70resent=1').view.present).toBe(true);
  });
});

describe('withViewOptions', () => {
  it('appends the keys that are on, and removes the ones that are off', () => {
    expect(withViewOptions(DESIGN, { present: true, embed: false })).toBe(`${DESIGN}&present=1`);
    expect(withViewOptions(`${DESIGN}&present=1`, { present: false, embed: false })).toBe(DESIGN);
    expect(withViewOptions('', { present: false, embed: true })).toBe('#embed=1');
    expect(withViewOptions('', DEFAULT_VIEW)).toBe('');
  });

  it('round-trips: the keys written are the keys read, and the rest is untouched', () => {
    fc.assert(
      fc.property(fc.boolean(), fc.boolean(), fc.boolean(), (present, embed, before) => {
        const start = before ? `${DESIGN}&present=1` : DESIGN;
        const written = withViewOptions(start, { present, embed });
        const split = splitViewOptions(written);
        expect(split.view).toEqual({ present, embed });
        expect(split.rest).toBe(DESIGN);
      }),
    );
  });
});

describe('a link of nothing but lang=', () => {
  it('chooses the language and leaves the design alone', () => {
    expect(splitViewOptions('#lang=it')).toEqual({ view: { present: false, embed: false }, rest: '', error: null, lang: 'it' });
    expect(splitViewOptions('#lang=fr&present=1')).toMatchObject({ view: { present: true }, rest: '', lang: 'fr' });
  });

  it('stays with the design when the link has one', () => {
    expect(splitViewOptions('#family=bspline&N=3&M=2&lang=es')).toMatchObject({ rest: '#family=bspline&N=3&M=2&lang=es' });
    expect(splitViewOptions('#family=bspline&N=3&M=2&lang=es').lang).toBeUndefined();
  });

  it('says what is wrong with a tag that is not one, and opens nothing', () => {
    const split = splitViewOptions('#lang=%3Cscript%3E');
    expect(split.rest).toBe('');
    expect(split.lang).toBeUndefined();
    expect(split.error).toMatch(/lang must be a language tag/);
  });
});
