import { spawn, type ChildProcess } from 'node:child_process';
import { once } from 'node:events';
import { existsSync, readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { DEFAULT_HASH, maskTitles } from './app';
import { extraPort } from './ports';

/**
 * The offline reload needs a server that can really be switched off, so this spec starts its own copy of the
 * static server (on RIPPLET_PORT + 2, at a sub-path of its own) over the same built folder.
 */

// The service worker is what these tests are about (playwright.config.ts blocks it elsewhere).
test.use({ serviceWorkers: 'allow' });

function serverPort(baseURL: string): number {
  return extraPort(baseURL, 2);
}

async function startServer(baseURL: string, base: string): Promise<ChildProcess> {
  const root = process.env.RIPPLET_DIST ?? 'dist';
  // Like Cloudflare Pages, this host does not serve the build's _headers file: the worker must install without it.
  const server = spawn(process.execPath, ['scripts/serve.mjs', '--port', String(serverPort(baseURL)), '--base', base, '--root', root, '--hide', '_headers'], { stdio: ['ignore', 'pipe', 'inherit'] });
  await once(server.stdout!, 'data');
  return server;
}

async function stopServer(server: ChildProcess): Promise<void> {
  if (server.exitCode !== null || server.signalCode !== null) return;
  server.kill();
  await once(server, 'exit');
}

async function curveDrawn(page: Page): Promise<void> {
  await expect(page.locator('svg[aria-label="Curve editor"] path.curve')).toHaveAttribute('d', /^M/);
  await expect(page.locator('svg[aria-label="Refinable function"] path.phi-line')).toHaveAttribute('d', /^M/);
  await expect.poll(async () => (await maskTitles(page)).length).toBe(7);
}

test('with the network off, a reload after the first visit draws the curve and loads every later chunk, from any sub-path, on a host that answers 404 for _headers', async ({ page, baseURL }) => {
  const base = '/courses/2026/spring/ripplet/';
  const server = await startServer(baseURL!, base);
  try {
    const url = `http://127.0.0.1:${serverPort(baseURL!)}${base}${DEFAULT_HASH}`;
    expect((await page.request.get(new URL('_headers', url).href)).status()).toBe(404);
    await page.goto(url);
    await curveDrawn(page);
    // The service worker has cached the build and taken control of the page.
    await expect.poll(() => page.evaluate(() => navigator.serviceWorker.controller?.scriptURL ?? '')).toBe(`http://127.0.0.1:${serverPort(baseURL!)}${base}sw.js`);

    await stopServer(server);
    await expect(page.request.get(url, { timeout: 2000 })).rejects.toThrow();
    await page.reload();
    await curveDrawn(page);
    expect(await page.evaluate(() => location.hash)).toBe(DEFAULT_HASH);
    // The chunks loaded after the first frame come from the cache too: the panels, and side by side on first use.
    await expect(page.getByRole('heading', { name: 'Figures' })).toBeVisible();
    await page.getByRole('button', { name: 'Compare', exact: true }).first().click();
    await expect(page.locator('svg[aria-label="Curve editor (right)"] path.curve')).toHaveAttribute('d', /^M/);
  } finally {
    await stopServer(server);
  }
});

test('the page links a web app manifest whose name, start URL and icons resolve under the sub-path', async ({ page, baseURL }) => {
  await page.goto('./');
  const href = await page.locator('link[rel="manifest"]').getAttribute('href');
  const manifestUrl = new URL(href!, baseURL);
  expect(manifestUrl.href.startsWith(baseURL!)).toBe(true);
  const response = await page.request.get(manifestUrl.href);
  expect(response.ok()).toBe(true);
  type Image = { src: string; sizes: string; type: string };
  const manifest = (await response.json()) as { id: string; name: string; short_name: string; start_url: string; display: string; icons: Image[]; screenshots: (Image & { form_factor: string })[] };
  expect(new URL(manifest.id, manifestUrl).href).toBe(baseURL);
  expect(manifest.screenshots.map((shot) => shot.form_factor).sort()).toEqual(['narrow', 'wide']);
  expect(manifest.short_name).toBe('Ripplet');
  expect(new URL(manifest.start_url, manifestUrl).href).toBe(baseURL);
  expect(manifest.display).toBe('standalone');
  const sizes = manifest.icons.map((icon) => icon.sizes);
  expect(sizes).toEqual(expect.arrayContaining(['192x192', '512x512']));
  const ogImage = await page.locator('meta[property="og:image"]').getAttribute('content');
  expect(await page.locator('meta[name="twitter:card"]').getAttribute('content')).toBe('summary_large_image');
  for (const icon of [...manifest.icons, ...manifest.screenshots, { src: new URL(ogImage!, baseURL).href, sizes: '1200x630', type: 'image/png' }]) {
    const file = await page.request.get(new URL(icon.src, manifestUrl).href);
    expect(file.ok(), icon.src).toBe(true);
    if (icon.type !== 'image/png') continue;
    // PNG: the IHDR chunk holds the width and height as big-endian 32-bit integers.
    const png = await file.body();
    const [w, h] = icon.sizes.split('x').map(Number);
    expect([png.readUInt32BE(16), png.readUInt32BE(20)], icon.src).toEqual([w, h]);
  }
});

test('the built page has no inline script, and loads the service worker only from its own folder', async ({ page, baseURL }) => {
  const dist = process.env.RIPPLET_DIST ?? 'dist';
  // GitHub Pages publishes files that start with _ only beside a .nojekyll.
  expect(existsSync(`${dist}/.nojekyll`)).toBe(true);
  const html = readFileSync(`${dist}/index.html`, 'utf8');
  for (const tag of html.match(/<script\b[^>]*>[\s\S]*?<\/script>/g) ?? []) expect(tag, 'every script is a file').toMatch(/<script\b[^>]*\bsrc=[^>]*><\/script>/);
  await page.goto('./');
  await expect.poll(() => page.evaluate(async () => (await navigator.serviceWorker.getRegistration())?.scope ?? '')).toBe(baseURL);
});
