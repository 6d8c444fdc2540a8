import { createServer, type Server } from 'node:http';
import type { FrameLocator, Page } from '@playwright/test';
import { extraPort } from './ports';

/**
 * Another site for the app to be framed by: a page served from 'localhost' on the next port (RIPPLET_PORT + 1),
 * while the app is served from 127.0.0.1, so the app's frame is cross-origin and cross-site. It is a real server,
 * not a routed reply: Chrome lets only a page known to be on the local network frame a local one.
 */
export interface HostSite {
  /** Opens the host page with this HTML as its body and returns the (first) frame in it. */
  open(page: Page, body: string): Promise<FrameLocator>;
  close(): Promise<void>;
}

export async function startHostSite(baseURL: string): Promise<HostSite> {
  let body = '';
  const port = extraPort(baseURL, 1);
  const server: Server = createServer((_, response) => {
    response.writeHead(200, { 'Content-Type': 'text/html; charset=utf-8' });
    response.end(`<!doctype html><html lang="en"><title>Lecture</title><body style="margin:0">${body}</body></html>`);
  });
  await new Promise<void>((resolve) => server.listen(port, 'localhost', resolve));
  return {
    async open(page, html) {
      body = html;
      await page.goto(`http://localhost:${port}/lecture.html`);
      return page.frameLocator('iframe');
    },
    close: () => new Promise<void>((resolve) => server.close(() => resolve())),
  };
}

/** An <iframe> of the given size showing src. */
export const iframe = (src: string, width = 800, height = 450) =>
  `<iframe src="${src}" width="${width}" height="${height}" title="Ripplet" style="border:0"></iframe>`;
