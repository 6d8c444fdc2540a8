import { mkdtemp, readFile, rm, writeFile } from 'node:fs/promises';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { openApp } from './app';
import type { Design } from '../../src/state/types';

type Ripplet = { state(): { design: Design }; frame(): { endsFallback?: string } | null };
const design = (page: Page): Promise<Design> => page.evaluate(() => (window as unknown as { ripplet: Ripplet }).ripplet.state().design);

test('a 50 MB file is read and checked off the main thread, with progress, and opens', async ({ page }) => {
  test.setTimeout(90_000);
  const square: Design = { scheme: { family: 'bspline', N: 2, M: 2 }, points: [[0, 0], [3, 0], [3, 2], [0, 2]], closed: true, ends: 'free', level: 'auto' };
  // A valid ripplet/1 file whose bulk is an output curve of 1.4 million points.
  const pair = '[0.123456789012345,0.987654321098765]';
  const curve = Array.from({ length: 1_400_000 }, () => pair).join(',');
  const text = `{"format":"ripplet/1","scheme":{"family":"bspline","N":2,"M":2},"closed":true,"ends":"free","controlPoints":[[0,0],[3,0],[3,2],[0,2]],"level":"auto","curve":[${curve}]}`;
  expect(text.length).toBeGreaterThan(50 * 2 ** 20);
  const dir = await mkdtemp(join(tmpdir(), 'ripplet-big-'));
  const path = join(dir, 'big.json');
  await writeFile(path, text);

  await openApp(page);
  // Every main-thread task over 50 ms, from here on.
  await page.evaluate(() => {
    const w = window as unknown as { longTasks: number[] };
    w.longTasks = [];
    new PerformanceObserver((list) => {
      for (const entry of list.getEntries()) w.longTasks.push(entry.duration);
    }).observe({ type: 'longtask' });
  });
  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.getByRole('button', { name: 'Import JSON', exact: true }).click()]);
  await chooser.setFiles(path);
  await expect(page.getByRole('progressbar', { name: 'Import progress' })).toBeVisible();
  await expect(page.getByRole('status').filter({ hasText: /^(Reading big\.json: [\d.]+ of 5\d\.\d MB|Checking big\.json …)$/ })).toBeVisible();
  await expect.poll(() => design(page), { timeout: 60_000 }).toEqual(square);
  await expect(page.getByRole('progressbar', { name: 'Import progress' })).toBeHidden();
  const longest = await page.evaluate(() => Math.max(0, ...(window as unknown as { longTasks: number[] }).longTasks));
  // Parsing and checking 50 MB on the page was one task of 2.1 s (more on a busy machine). Now no task comes
  // near that: tasks are timed by the wall clock, and on a shared 2-core machine, with the worker parsing on one
  // core, a task of a few milliseconds can be kept waiting for a core for a few hundred.
  expect(longest).toBeLessThan(1000);
  await rm(dir, { recursive: true });
});

test('a file whose interpolated ends fell back to free ends says free, and notes why', async ({ page }) => {
  // h = 0 makes a_0 = 0: no blending B-basis, so the open curve is drawn with free ends.
  await openApp(page, '#family=pitolli&h=0&N=2&M=2&closed=0&ends=interpolate&pts=0,0;1,1;2,0;3,1;4,0;5,1');
  await expect.poll(() => page.evaluate(() => (window as unknown as { ripplet: Ripplet }).ripplet.frame()?.endsFallback ?? null)).not.toBeNull();
  await expect(page.getByRole('status').filter({ hasText: 'Interpolated ends are not available here' })).toContainText('drawing free ends.');
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Export JSON', exact: true }).click()]);
  const file = JSON.parse(await readFile((await download.path())!, 'utf8')) as Record<string, unknown>;
  expect(file.ends).toBe('free');
  expect(file.note).toMatch(/^Interpolated ends were asked for but are not available for this design \(.+\); the curve was drawn, and is written here, with free ends\.$/);
  expect((await design(page)).ends).toBe('interpolate');
});
