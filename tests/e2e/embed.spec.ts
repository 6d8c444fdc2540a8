import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { DEFAULT_HASH, openApp, settled } from './app';
import { iframe, startHostSite, type HostSite } from './hostPage';

/** Waits until the framed app has written its design (the link, and with it the autosave): after that a storage fault would show. */
async function designWritten(page: Page, key: string): Promise<void> {
  const app = () => page.frames().find((f) => f !== page.mainFrame());
  await expect.poll(() => app()?.evaluate(() => location.hash) ?? '').toContain(key);
}

let host: HostSite;
test.beforeAll(async ({ baseURL }) => {
  host = await startHostSite(baseURL!);
});
test.afterAll(() => host.close());

test.describe('embed=1 in an 800 × 450 frame of another site', () => {
  test.use({ viewport: { width: 1000, height: 700 } });

  test('shows the curve on at least 60 % of the frame, with the sliders and no toolbar, teaching panels or notice', async ({ page, baseURL }) => {
    const frame = await host.open(page, iframe(`${baseURL}${DEFAULT_HASH}&embed=1`));
    const curve = frame.locator('svg[aria-label="Curve editor"] path.curve');
    await expect(curve).toHaveAttribute('d', /^M/);

    const box = (await page.locator('iframe').boundingBox())!;
    const editor = (await frame.locator('svg[aria-label="Curve editor"]').boundingBox())!;
    const w = Math.min(editor.x + editor.width, box.x + box.width) - Math.max(editor.x, box.x);
    const h = Math.min(editor.y + editor.height, box.y + box.height) - Math.max(editor.y, box.y);
    expect((w * h) / (box.width * box.height), 'the share of the frame the drawing takes').toBeGreaterThanOrEqual(0.6);
    // The curve is drawn inside that area, not off to one side.
    const drawn = (await curve.boundingBox())!;
    expect(drawn.width * drawn.height).toBeGreaterThan(0.25 * w * h);

    for (const name of ['h', 'N', 'M']) await expect(frame.getByRole('slider', { name, exact: true })).toBeVisible();
    await expect(frame.getByRole('combobox', { name: 'Scheme' })).toBeVisible();
    await expect(frame.getByRole('toolbar')).toBeHidden();
    await expect(frame.getByRole('region', { name: 'Teaching' })).toBeHidden();
    await expect(frame.getByRole('complementary', { name: 'Details' })).toBeHidden();
    await expect(frame.getByRole('link', { name: 'Open in Ripplet' })).toBeVisible();

    // An edit (which the autosave would store) brings no storage banner either.
    await frame.getByRole('slider', { name: 'h', exact: true }).fill('0.25');
    await expect(frame.getByRole('slider', { name: 'h', exact: true })).toHaveValue('0.25');
    await designWritten(page, 'h=0.25');
    await expect(frame.locator('.notice')).toHaveCount(0);
  });

  test('the full app in a frame of another site shows no storage warning either', async ({ page, baseURL }) => {
    const frame = await host.open(page, iframe(`${baseURL}`));
    await expect(frame.locator('svg[aria-label="Curve editor"] path.curve')).toHaveAttribute('d', /^M/);
    await frame.getByRole('slider', { name: 'h', exact: true }).fill('0.25');
    await designWritten(page, 'h=0.25');
    await expect(frame.locator('.notice')).toHaveCount(0);
  });
});

test('Open in Ripplet links to the full app with the embedded design, in a new tab', async ({ page }) => {
  await openApp(page, `${DEFAULT_HASH.replace('h=0.5', 'h=0.25')}&embed=1`);
  const link = page.getByRole('link', { name: 'Open in Ripplet' });
  await expect(link).toHaveAttribute('target', '_blank');
  const href = new URL((await link.getAttribute('href'))!);
  const params = new URLSearchParams(href.hash.slice(1));
  expect(params.get('h')).toBe('0.25');
  expect(params.has('embed')).toBe(false);
});

test('Embed copies an <iframe> snippet of the current design, which shows that design in embed mode', async ({ page, context, baseURL }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await openApp(page, DEFAULT_HASH.replace('h=0.5', 'h=0.75'));
  await page.getByRole('button', { name: 'Embed', exact: true }).click();
  await expect(page.getByRole('status').filter({ hasText: 'Embed code copied' })).toBeVisible();
  const snippet = await page.evaluate(() => navigator.clipboard.readText());
  expect(snippet).toMatch(/^<iframe [^>]*><\/iframe>$/);
  expect(snippet).toContain('width="800" height="450"');
  expect(snippet).toMatch(/title="Ripplet: [^"]+"/);
  const src = /src="([^"]+)"/.exec(snippet)![1]!;
  expect(src.startsWith(baseURL!)).toBe(true);
  const params = new URLSearchParams(new URL(src).hash.slice(1));
  expect(params.get('embed')).toBe('1');
  expect(params.get('h')).toBe('0.75');

  const embedded = await context.newPage();
  const frame = await host.open(embedded, snippet);
  await expect(frame.locator('svg[aria-label="Curve editor"] path.curve')).toHaveAttribute('d', /^M/);
  await expect(frame.getByRole('slider', { name: 'h', exact: true })).toHaveValue('0.75');
  await expect(frame.getByRole('toolbar')).toBeHidden();
  await embedded.close();
});

test.describe('an embed opens in its own layout', () => {
  for (const viewport of [{ width: 800, height: 450 }, { width: 560, height: 315 }]) {
    for (const hash of [`${DEFAULT_HASH}&embed=1`, '#fig=pitolli-6&embed=1']) {
      test(`${hash.slice(-24)} at ${viewport.width} × ${viewport.height}: the page never shows the toolbar first (layout shift under 0.1, Web Vitals' good)`, async ({ page }) => {
        await page.setViewportSize(viewport);
        await page.addInitScript(() => {
          const shifts: number[] = [];
          (window as unknown as { shifts: number[] }).shifts = shifts;
          new PerformanceObserver((list) => {
            for (const entry of list.getEntries()) shifts.push((entry as unknown as { value: number }).value);
          }).observe({ type: 'layout-shift', buffered: true });
        });
        await openApp(page, hash);
        // The last parts to arrive: the legend, and the Listen strip (shown or not, it is built in either case).
        await expect(page.locator('.editor-legend li').first()).toBeVisible();
        await expect(page.locator('.nonvisual-strip').first()).toBeAttached();
        await settled(page);
        const total = await page.evaluate(() => (window as unknown as { shifts: number[] }).shifts.reduce((a, b) => a + b, 0));
        expect(total, 'cumulative layout shift of the embed while it loads').toBeLessThan(0.1);
      });
    }
  }
});
