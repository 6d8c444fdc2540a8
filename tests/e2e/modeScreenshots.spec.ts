import { mkdirSync, readFileSync } from 'node:fs';
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { DEFAULT_HASH, maskTitles, openApp, settled } from './app';
import { iframe, startHostSite, type HostSite } from './hostPage';
import { imageDir } from './imageDir';

/**
 * The README's pictures of each mode, at phone and desktop size, taken from the built app: screenshots/*.png (see imageDir.ts).
 * Each is checked to be a PNG of the size asked for, so that a broken page cannot pass for a picture.
 */
const DIR = imageDir('screenshots/');
const PHONE = { width: 390, height: 844 };
const DESKTOP = { width: 1280, height: 800 };

let host: HostSite;
test.beforeAll(async ({ baseURL }) => {
  mkdirSync(DIR, { recursive: true });
  host = await startHostSite(baseURL!);
});
test.afterAll(() => host.close());

async function drawn(page: Page): Promise<void> {
  await expect(page.locator('svg[aria-label="Refinable function"] path.phi-line')).toHaveAttribute('d', /^M/);
  await expect.poll(async () => (await maskTitles(page)).length).toBeGreaterThan(0);
  await page.evaluate(() => document.fonts.ready);
}

async function save(page: Page, name: string, size: { width: number; height: number }): Promise<void> {
  const path = `${DIR}${name}.png`;
  await page.screenshot({ path, animations: 'disabled' });
  // PNG: 8-byte signature, then the IHDR chunk with width and height as big-endian 32-bit integers.
  const png = readFileSync(path);
  expect(png.subarray(1, 4).toString('latin1')).toBe('PNG');
  expect([png.readUInt32BE(16), png.readUInt32BE(20)]).toEqual([size.width, size.height]);
}

/** Opens Fig. 6 from the Figures card, which starts closed on a phone. */
async function openFigure6(page: Page): Promise<void> {
  const figures = page.getByRole('button', { name: 'Figures', exact: true });
  if ((await figures.getAttribute('aria-expanded')) === 'false') await figures.click();
  await page.getByRole('button', { name: 'Pitolli Fig. 6', exact: true }).click();
}

/** Presses a toolbar button, from under More where a narrow toolbar keeps it. */
async function toolbarButton(page: Page, name: string): Promise<void> {
  const more = page.getByRole('button', { name: 'More', exact: true });
  if (await more.isVisible()) await more.click();
  await page.getByRole('toolbar', { name: 'Toolbar' }).getByRole('button', { name, exact: true }).click();
}

for (const [device, size] of [['phone', PHONE], ['desktop', DESKTOP]] as const) {
  test.describe(`on a ${device}`, () => {
    test.use({ viewport: size });

    test(`the page, light and dark, is captured to screenshots/page-${device}.png and dark-${device}.png`, async ({ page }) => {
      await openApp(page);
      await drawn(page);
      await save(page, `page-${device}`, size);
      await page.emulateMedia({ colorScheme: 'dark' });
      await openFigure6(page);
      await page.evaluate(() => window.scrollTo(0, 0));
      await drawn(page);
      await save(page, `dark-${device}`, size);
    });

    test(`presentation mode with Fig. 6 is captured to screenshots/present-${device}.png`, async ({ page }) => {
      await openApp(page);
      await openFigure6(page);
      await toolbarButton(page, 'Present');
      await expect(page.getByRole('button', { name: 'Leave presentation' })).toBeVisible();
      await page.evaluate(() => window.scrollTo(0, 0));
      await drawn(page);
      await settled(page);
      await save(page, `present-${device}`, size);
    });

    test(`side by side (compare=) with Fig. 6 is captured to screenshots/compare-${device}.png`, async ({ page }) => {
      await openApp(page);
      await openFigure6(page);
      await expect(page.locator('svg[aria-label="Curve editor (right)"] path.curve')).toHaveAttribute('d', /^M/);
      // On a phone the two drawings stand one under the other: the picture starts at the first.
      const top = device === 'phone' ? (await page.locator('svg[aria-label="Curve editor"]').boundingBox())!.y - 40 : 0;
      await page.evaluate((y) => window.scrollTo(0, y), top);
      await drawn(page);
      await settled(page);
      await save(page, `compare-${device}`, size);
    });

    test(`embed mode in another site's frame is captured to screenshots/embed-${device}.png`, async ({ page, baseURL }) => {
      const frame = { width: size.width === PHONE.width ? 360 : 800, height: size.width === PHONE.width ? 560 : 450 };
      const body = `<main style="font: 18px/1.5 Georgia, serif; max-width: ${frame.width}px; margin: 16px auto; padding: 0 15px">
        <h1 style="font-size: 24px">Lecture 7: shape-preserving subdivision</h1>
        <p>Move h and watch the corners of the curve: below, the scheme of Pitolli's Fig. 6.</p>
        ${iframe(`${baseURL}${DEFAULT_HASH.replace('M=3', 'M=2').replace('h=0.5', 'h=0.75')}&embed=1`, frame.width, frame.height)}
      </main>`;
      const app = await host.open(page, body);
      await expect(app.locator('svg[aria-label="Curve editor"] path.curve')).toHaveAttribute('d', /^M/);
      await settled(page.frames().find((f) => f !== page.mainFrame())!);
      await save(page, `embed-${device}`, size);
    });
  });
}
