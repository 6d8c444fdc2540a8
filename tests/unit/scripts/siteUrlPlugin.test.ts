import { describe, expect, it } from 'vitest';
import { siteUrl } from '../../../scripts/siteUrlPlugin';

const HTML = '<head><meta property="og:type" content="website" /><meta property="og:image" content="./og-image.png" /><meta name="twitter:image" content="./og-image.png" /></head>';

const transform = (site: string | undefined): string => {
  const hook = siteUrl(site).transformIndexHtml as (html: string) => string;
  return hook(HTML);
};

describe('siteUrl', () => {
  it('leaves the preview relative when no site URL is given', () => {
    expect(transform(undefined)).toBe(HTML);
    expect(transform('')).toBe(HTML);
  });

  it('makes both preview images absolute under the site folder and adds og:url', () => {
    const html = transform('https://example.org/courses/ripplet');
    expect(html.match(/content="https:\/\/example\.org\/courses\/ripplet\/og-image\.png"/g)).toHaveLength(2);
    expect(html).toContain('<meta property="og:url" content="https://example.org/courses/ripplet/" />');
    expect(html).not.toContain('./og-image.png');
  });

  it('refuses a site URL that is not http(s)', () => {
    expect(() => transform('javascript:alert(1)')).toThrow(/RIPPLET_SITE_URL/);
  });
});
