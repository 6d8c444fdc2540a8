import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { controlPoint, curveData, DEFAULT_HASH, openApp } from './app';
import type { Design } from '../../src/state/types';

const design = (page: Page): Promise<Design> =>
  page.evaluate(() => (window as unknown as { ripplet: { state(): { design: Design } } }).ripplet.state().design);

/** Nudges control point 2 right and waits until the curve is redrawn. */
async function nudge(page: Page): Promise<void> {
  const before = await curveData(page);
  const x = (await design(page)).points[1]![0];
  await controlPoint(page, 2).focus();
  await page.keyboard.press('ArrowRight');
  await expect.poll(async () => (await design(page)).points[1]![0]).toBeCloseTo(x + 0.01, 9);
  await expect.poll(() => curveData(page)).not.toBe(before);
}

/** How many writes the patched storage has refused so far. */
const refusedWrites = (page: Page) => (): Promise<number> =>
  page.evaluate(() => (window as unknown as { refusedWrites: number }).refusedWrites);

/** Makes every read of window.localStorage throw, as a browser that refuses the page storage does. */
async function blockStorage(page: Page): Promise<void> {
  await page.addInitScript(() => {
    Object.defineProperty(window, 'localStorage', {
      configurable: true,
      get() {
        throw new DOMException('The operation is insecure.', 'SecurityError');
      },
    });
  });
}

test('a full storage (QuotaExceededError) gives one warning while editing, and the app keeps working', async ({ page }) => {
  await page.addInitScript(() => {
    const w = window as unknown as { refusedWrites: number };
    w.refusedWrites = 0;
    Storage.prototype.setItem = function setItem(): void {
      w.refusedWrites++;
      throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
    };
  });
  await openApp(page, DEFAULT_HASH);
  await nudge(page);
  // The tab records its design at start, and the autosave writes after an edit: one warning for all.
  const afterFirst = await expect.poll(refusedWrites(page)).toBeGreaterThan(0).then(() => refusedWrites(page)());
  await nudge(page);
  await expect.poll(refusedWrites(page)).toBeGreaterThan(afterFirst);
  const warning = page.getByRole('status').filter({ hasText: 'browser storage is full (QuotaExceededError) while autosaving' });
  await expect(warning).toHaveCount(1);
  await expect(warning).toContainText('export your design as JSON');

  // Later edits work and do not repeat the warning.
  const beforeLater = await refusedWrites(page)();
  await nudge(page);
  await nudge(page);
  await expect.poll(refusedWrites(page)).toBeGreaterThan(beforeLater);
  await expect(warning).toHaveCount(1);

  // Saving a named design says why it failed; the dialog and the app stay usable.
  await page.getByRole('button', { name: 'Saved designs', exact: true }).click();
  const dialog = page.getByRole('dialog', { name: 'Saved designs' });
  await dialog.getByLabel('Name', { exact: true }).fill('Kept');
  await dialog.getByRole('button', { name: 'Save', exact: true }).click();
  await expect(dialog.getByText('browser storage is full (QuotaExceededError) while writing ripplet/designs')).toBeVisible();
  await dialog.getByRole('button', { name: 'Close', exact: true }).click();
  await nudge(page);
  expect((await design(page)).points[1]).toEqual([1.05, 0]);
});

test('with storage blocked (SecurityError) the app still starts, says so, and can be edited', async ({ page }) => {
  await blockStorage(page);
  await openApp(page);
  await expect(page.getByRole('status').filter({ hasText: 'browser storage is unavailable (private mode or disabled), so your work is not saved between visits' })).toBeVisible();
  await nudge(page);
  await page.getByRole('button', { name: 'Saved designs', exact: true }).click();
  const dialog = page.getByRole('dialog', { name: 'Saved designs' });
  await expect(dialog.getByText('browser storage is unavailable (private mode or disabled)')).toBeVisible();
  await page.keyboard.press('Escape');
  await nudge(page);
});

test('with storage blocked a share link still opens, and says that nothing is saved', async ({ page }) => {
  await blockStorage(page);
  await openApp(page, '#family=bspline&N=2&M=2&closed=1&pts=0,0;3,0;3,2;0,2');
  expect(await design(page)).toEqual({ scheme: { family: 'bspline', N: 2, M: 2 }, points: [[0, 0], [3, 0], [3, 2], [0, 2]], closed: true, ends: 'free', level: 'auto' });
  await expect(page.getByRole('status').filter({ hasText: 'Opened the shared link. Browser storage is unavailable (private mode or disabled), so your work is not saved between visits.' })).toBeVisible();
  await nudge(page);
});
