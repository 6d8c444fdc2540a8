import { describe, expect, it } from 'vitest';
import { EMBED_SIZE, embedSnippet } from '../../../../src/ui/modes/embedSnippet';

/** The attributes of the one <iframe> element in html, decoded as an HTML parser would decode these. */
function iframeAttributes(html: string): Map<string, string> {
  const tag = /^<iframe ([^>]*)><\/iframe>$/.exec(html)?.[1];
  if (tag === undefined) throw new Error(`not one iframe element: ${html}`);
  const decode = (text: string): string => text.replace(/&quot;/g, '"').replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&amp;/g, '&');
  return new Map([...tag.matchAll(/([a-z]+)="([^"]*)"/g)].map((m) => [m[1]!, decode(m[2]!)]));
}

describe('embedSnippet', () => {
  const src = 'https://example.org/course/ripplet/#family=pitolli&h=0.5&N=2&M=3&closed=1&pts=0,0;1,0;1,1&embed=1';

  it('is one 800 × 450 iframe whose src is the link it was given, unchanged', () => {
    const attributes = iframeAttributes(embedSnippet(src, 'Ripplet'));
    expect(attributes.get('src')).toBe(src);
    expect(attributes.get('width')).toBe(String(EMBED_SIZE.width));
    expect(attributes.get('height')).toBe(String(EMBED_SIZE.height));
    expect(EMBED_SIZE.width / EMBED_SIZE.height).toBeCloseTo(16 / 9, 10);
  });

  it('has a title for screen readers and lazy loading', () => {
    const attributes = iframeAttributes(embedSnippet(src, 'Ripplet: Pitolli h-family'));
    expect(attributes.get('title')).toBe('Ripplet: Pitolli h-family');
    expect(attributes.get('loading')).toBe('lazy');
  });

  it('cannot be broken out of by quotes or markup in its title or address', () => {
    const html = embedSnippet('https://x.org/?a="b"<c>&amp;d', 'a "quoted" <b>title</b>');
    expect(html.match(/</g)).toHaveLength(2);
    const attributes = iframeAttributes(html);
    expect(attributes.get('title')).toBe('a "quoted" <b>title</b>');
    expect(attributes.get('src')).toBe('https://x.org/?a="b"<c>&amp;d');
  });
});
