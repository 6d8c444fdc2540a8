/** The size of the frame the Embed button offers: 16 : 9, a slide's shape. */
export const EMBED_SIZE = { width: 800, height: 450 } as const;

const attribute = (text: string): string => text.replace(/&(?=[a-z0-9#]+;)/gi, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;').replace(/>/g, '&gt;');

/**
 * The <iframe> element that embeds a design, as HTML to paste into a page. src is the app's address with the
 * design's link and embed=1. A bare & before a key is valid HTML, and stays readable; only a & that would start a
 * character reference is escaped.
 */
export function embedSnippet(src: string, title: string): string {
  return `<iframe src="${attribute(src)}" width="${EMBED_SIZE.width}" height="${EMBED_SIZE.height}" title="${attribute(title)}" style="border: 0" loading="lazy" allow="fullscreen"></iframe>`;
}
