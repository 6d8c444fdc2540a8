import { createServer, type Server } from 'node:http';
import type { FrameLocator, Page } from '@playwright/test';
import { extraPort } from './ports';

/**
 * Another site for the app to be framed by: a page served from 'localhost' on the worker's first extra port (ports.ts),
 * while the app is served from 127.0.0.1, so the app's frame is cross-origin and cross-site. It is a real server,
 * not a routed reply: Chrome lets only a page known to be on the local network frame a local one.
 */
export interface HostSite {
  /**
   * Opens the host page with this HTML as its body and returns the (first) frame in it. With a head, the page
   * has that head and no inline style of its own (for a host with a strict CSP).
   */
  open(page: Page, body: string, options?: { readonly head?: string }): Promise<FrameLocator>;
  /** The host's origin, e.g. http://localhost:4174. */
  readonly origin: string;
  close(): Promise<void>;
}

/** Files the host serves besides its page, by path: a style sheet of its own, say. */
export type HostFiles = Readonly<Record<string, { readonly type: string; readonly text: string }>>;

export async function startHostSite(baseURL: string, files: HostFiles = {}): Promise<HostSite> {
  let body = '';
  let head: string | undefined;
  const port = extraPort(baseURL, 1);
  const server: Server = createServer((request, response) => {
    const file = files[new URL(request.url ?? '/', 'http://localhost').pathname];
    if (file !== undefined) {
      response.writeHead(200, { 'Content-Type': file.type });
      response.end(file.text);
      return;
    }
    response.writeHead(200, { 'Content-Type': 'text/html; charset=utf-8' });
    response.end(head === undefined
      ? `<!doctype html><html lang="en"><title>Lecture</title><body style="margin:0">${body}</body></html>`
      : `<!doctype html><html lang="en"><head><title>Lecture</title>${head}</head><body>${body}</body></html>`);
  });
  await new Promise<void>((resolve) => server.listen(port, 'localhost', resolve));
  return {
    origin: `http://localhost:${port}`,
    async open(page, html, options = {}) {
      body = html;
      head = options.head;
      await page.goto(`http://localhost:${port}/lecture.html`);
      return page.frameLocator('iframe >> nth=0');
    },
    close: () => new Promise<void>((resolve) => server.close(() => resolve())),
  };
}

/** An <iframe> of the given size showing src. */
export const iframe = (src: string, width = 800, height = 450) =>
  `<iframe src="${src}" width="${width}" height="${height}" title="Ripplet" style="border:0"></iframe>`;
