import { describe, expect, it } from 'vitest';
import { linkWithHash } from '../../../../src/ui/toolbar/copyLink';

const at = (href: string) => ({ href, hash: new URL(href).hash });

describe('linkWithHash', () => {
  it('replaces the current fragment with the design\'s', () => {
    expect(linkWithHash(at('https://example.org/a/ripplet/#family=bspline&N=2'), '#family=gpp&m=3&h=4'))
      .toBe('https://example.org/a/ripplet/#family=gpp&m=3&h=4');
  });

  it('adds the fragment to an address without one, keeping the path and query', () => {
    expect(linkWithHash(at('https://example.org/a/ripplet/?lang=en'), '#family=gpp')).toBe('https://example.org/a/ripplet/?lang=en#family=gpp');
  });

  it('drops a bare trailing "#"', () => {
    expect(linkWithHash({ href: 'https://example.org/r/#', hash: '' }, '#x=1')).toBe('https://example.org/r/#x=1');
  });
});
