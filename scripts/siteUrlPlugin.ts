import type { Plugin } from 'vite';

/**
 * Link previews (Open Graph, Twitter) need absolute URLs, which a build meant for any sub-path cannot know. With
 * RIPPLET_SITE_URL set (the deployed folder's address, e.g. https://example.org/ripplet/), the preview image's URL is
 * made absolute and og:url is added; without it they stay relative, which browsers and most chat apps resolve.
 */
export function siteUrl(site = process.env.RIPPLET_SITE_URL): Plugin {
  return {
    name: 'ripplet:site-url',
    apply: 'build',
    transformIndexHtml(html) {
      if (site === undefined || site === '') return html;
      const base = new URL(site.endsWith('/') ? site : `${site}/`);
      if (base.protocol !== 'https:' && base.protocol !== 'http:') throw new Error(`RIPPLET_SITE_URL must be an http(s) URL, got ${site}`);
      const image = new URL('og-image.png', base).href;
      return html
        .replaceAll('content="./og-image.png"', `content="${image}"`)
        .replace('<meta property="og:type"', `<meta property="og:url" content="${base.href}" />\n    <meta property="og:type"`);
    },
  };
}
