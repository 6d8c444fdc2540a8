import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { controlPoint, openApp } from './app';
import type { Design } from '../../src/state/types';

const SQUARE = '#family=bspline&N=3&M=2&closed=1&pts=0,0;2,0;2,2;0,2';

const design = (page: Page): Promise<Design> =>
  page.evaluate(() => (window as unknown as { ripplet: { state(): { design: Design } } }).ripplet.state().design);

/** The designs every storage key holds, as JSON text: the autosaves and the saved designs alike. */
const storedTexts = (page: Page): Promise<string[]> =>
  page.evaluate(() => Object.keys(localStorage).map((key) => localStorage.getItem(key) ?? ''));

test('a link pasted into an open tab keeps the edited design it replaces in Saved designs, across a reload', async ({ page }) => {
  await openApp(page);
  await controlPoint(page, 2).focus();
  for (let i = 0; i < 4; i++) await page.keyboard.press('Shift+ArrowUp');
  await expect.poll(async () => (await design(page)).points[1]).toEqual([1, 0.4]);
  const edited = await design(page);
  const editedPoints = JSON.stringify(edited.points);
  await expect.poll(async () => (await storedTexts(page)).some((text) => text.includes(editedPoints))).toBe(true);

  await page.evaluate((hash) => {
    location.hash = hash;
  }, SQUARE);
  await expect.poll(async () => (await design(page)).points).toEqual([[0, 0], [2, 0], [2, 2], [0, 2]]);
  await expect(page.getByRole('status').filter({ hasText: "The design it replaced is kept in Saved designs → 'Before link'" })).toBeVisible();

  // Once the square is written everywhere, the edited design is still in storage, under Saved designs.
  await expect.poll(() => page.evaluate(() => JSON.parse(localStorage.getItem('ripplet/autosave') ?? 'null')?.design?.points)).toEqual([[0, 0], [2, 0], [2, 2], [0, 2]]);
  expect((await storedTexts(page)).some((text) => text.includes(editedPoints))).toBe(true);

  await page.reload();
  await page.getByRole('button', { name: 'Saved designs', exact: true }).click();
  await page.getByRole('button', { name: 'Open Before link', exact: true }).click();
  await expect.poll(async () => (await design(page)).points).toEqual(edited.points);
});

test('Undo after a pasted link brings back the design it replaced', async ({ page }) => {
  await openApp(page);
  await controlPoint(page, 3).focus();
  await page.keyboard.press('Shift+ArrowRight');
  await expect.poll(async () => (await design(page)).points[2]![0]).toBeCloseTo(0.6, 9);
  const edited = await design(page);
  await page.evaluate((hash) => {
    location.hash = hash;
  }, SQUARE);
  await expect.poll(async () => (await design(page)).scheme.family).toBe('bspline');
  await page.getByRole('button', { name: 'Undo', exact: true }).click();
  await expect.poll(() => design(page)).toEqual(edited);
});

test('a design file opened over an edited design keeps that design in Saved designs', async ({ page }) => {
  await openApp(page);
  await controlPoint(page, 2).focus();
  await page.keyboard.press('Shift+ArrowUp');
  await expect.poll(async () => (await design(page)).points[1]).toEqual([1, 0.1]);
  const file = { format: 'ripplet/1', scheme: { family: 'bspline', N: 3, M: 2 }, closed: true, ends: 'free', level: 'auto', controlPoints: [[0, 0], [2, 0], [2, 2], [0, 2]] };
  await page.locator('input[type=file][accept*="json"]').setInputFiles({ name: 'square.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(file)) });
  await expect.poll(async () => (await design(page)).points).toEqual([[0, 0], [2, 0], [2, 2], [0, 2]]);
  await expect(page.getByRole('status').filter({ hasText: "Opened 'square.json'. The design it replaced is kept in Saved designs → 'Before file'" })).toBeVisible();
});

test('a UTF-16 design file with a byte-order mark opens', async ({ page }) => {
  await openApp(page);
  const file = JSON.stringify({ format: 'ripplet/1', scheme: { family: 'bspline', N: 2, M: 2 }, closed: true, ends: 'free', level: 'auto', controlPoints: [[0, 0], [3, 0], [3, 1], [0, 1]] });
  const utf16 = Buffer.concat([Buffer.from([0xff, 0xfe]), Buffer.from(file, 'utf16le')]);
  await page.locator('input[type=file][accept*="json"]').setInputFiles({ name: 'windows.json', mimeType: 'application/json', buffer: utf16 });
  await expect.poll(async () => (await design(page)).points).toEqual([[0, 0], [3, 0], [3, 1], [0, 1]]);
});
