import { spawn, type ChildProcess } from 'node:child_process';
import { once } from 'node:events';
import { cpSync, mkdtempSync, readdirSync, readFileSync, renameSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { DEFAULT_HASH } from './app';
import { extraPort } from './ports';

/**
 * A deploy seen from a browser that has the app cached: the server's files change under an open tab, and the new
 * build's service worker never finishes installing (one of its files is missing, as with a network drop).
 * This spec runs its own static server (RIPPLET_PORT + 3) over two copies of the built folder, in a temporary
 * directory: the build as built, and a "next" build whose entry script has a new name and whose worker fails.
 */
// The service worker is what these tests are about (playwright.config.ts blocks it elsewhere).
test.use({ serviceWorkers: 'allow' });

const BASE = '/deploy/ripplet/';

function portOf(baseURL: string): number {
  return extraPort(baseURL, 3);
}

async function serve(baseURL: string, root: string): Promise<ChildProcess> {
  const server = spawn(process.execPath, ['scripts/serve.mjs', '--port', String(portOf(baseURL)), '--base', BASE, '--root', root], { stdio: ['ignore', 'pipe', 'inherit'] });
  await once(server.stdout!, 'data');
  return server;
}

async function stop(server: ChildProcess): Promise<void> {
  if (server.exitCode !== null || server.signalCode !== null) return;
  server.kill();
  await once(server, 'exit');
}

/** The next build: the entry script renamed (new content hash), a new title, and a worker whose precache cannot finish unless `installs`. */
function nextBuild(from: string, to: string, installs = false): void {
  cpSync(from, to, { recursive: true });
  const html = readFileSync(join(to, 'index.html'), 'utf8');
  const entry = /src="\.\/assets\/(index-[^"]+\.js)"/.exec(html)![1]!;
  renameSync(join(to, 'assets', entry), join(to, 'assets', `next-${entry}`));
  writeFileSync(join(to, 'index.html'), html.replace(entry, `next-${entry}`).replace('</head>', `<meta name="ripplet-build" content="next"></head>`));
  const worker = readFileSync(join(to, 'sw.js'), 'utf8')
    .replace(/const VERSION = "[^"]*";/, 'const VERSION = "next-build";')
    .replace(`"./assets/${entry}"`, `"./assets/next-${entry}"`)
    .replace('const PRECACHE = [', installs ? 'const PRECACHE = [' : 'const PRECACHE = ["./assets/never-uploaded.js", ');
  writeFileSync(join(to, 'sw.js'), worker);
}

/** The mark the next build's page carries (the app sets the document's title itself, in the page's language). */
const nextBuildMark = (page: Page) => page.locator('meta[name="ripplet-build"][content="next"]');

async function drawn(page: Page): Promise<void> {
  await expect(page.locator('svg[aria-label="Curve editor"] path.curve')).toHaveAttribute('d', /^M/);
}

test('a deploy whose new worker never installs leaves the offline reload on the last complete build', async ({ page, baseURL }) => {
  const dir = mkdtempSync(join(tmpdir(), 'ripplet-deploy-'));
  const built = process.env.RIPPLET_DIST ?? 'dist';
  const next = join(dir, 'next');
  nextBuild(built, next);
  expect(readdirSync(join(next, 'assets')).some((name) => name.startsWith('next-index-'))).toBe(true);
  const url = `http://127.0.0.1:${portOf(baseURL!)}${BASE}${DEFAULT_HASH}`;
  let server = await serve(baseURL!, built);
  try {
    await page.goto(url);
    await drawn(page);
    await expect.poll(() => page.evaluate(() => navigator.serviceWorker.controller !== null)).toBe(true);

    // The deploy: the next build is served, and a reload online shows it (its worker fails to install).
    await stop(server);
    server = await serve(baseURL!, next);
    await page.reload();
    await expect(nextBuildMark(page)).toHaveCount(1);
    await drawn(page);

    // Offline, the old worker serves its own build, whole: never the next page without its files.
    await stop(server);
    await page.reload();
    await drawn(page);
    await expect(nextBuildMark(page)).toHaveCount(0);
  } finally {
    await stop(server);
    rmSync(dir, { recursive: true, force: true });
  }
});

test('a tab left open when a new build is deployed offers the reload, and the reload opens the new build', async ({ page, baseURL }) => {
  const dir = mkdtempSync(join(tmpdir(), 'ripplet-deploy-'));
  const next = join(dir, 'next');
  nextBuild(process.env.RIPPLET_DIST ?? 'dist', next, true);
  const url = `http://127.0.0.1:${portOf(baseURL!)}${BASE}${DEFAULT_HASH}`;
  let server = await serve(baseURL!, process.env.RIPPLET_DIST ?? 'dist');
  try {
    await page.goto(url);
    await drawn(page);
    await expect.poll(() => page.evaluate(() => navigator.serviceWorker.controller !== null)).toBe(true);
    await stop(server);
    server = await serve(baseURL!, next);
    // The tab comes back into view (a lecturer returning to it): it asks for sw.js again and finds the new build.
    await page.evaluate(() => document.dispatchEvent(new Event('visibilitychange')));
    const notice = page.locator('.notice').filter({ hasText: 'A new version is ready' });
    await expect(notice).toBeVisible();
    await expect(nextBuildMark(page)).toHaveCount(0);
    await notice.getByRole('button', { name: 'Reload' }).click();
    await expect(nextBuildMark(page)).toHaveCount(1);
    await drawn(page);
  } finally {
    await stop(server);
    rmSync(dir, { recursive: true, force: true });
  }
});
