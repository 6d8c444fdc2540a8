import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { controlPoint, curve, openApp, setSlider } from './app';
import { formatLink } from '../../src/state/link/link';
import type { Design } from '../../src/state/types';

const AUTOSAVE_KEY = 'ripplet/autosave';

function design(page: Page): Promise<Design> {
  return page.evaluate(() => (window as unknown as { ripplet: { state(): { design: Design } } }).ripplet.state().design);
}

/** Waits until the autosave holds exactly `expected`. */
async function autosaved(page: Page, expected: Design): Promise<void> {
  await expect
    .poll(() => page.evaluate((key) => JSON.parse(localStorage.getItem(key) ?? 'null')?.design ?? null, AUTOSAVE_KEY))
    .toEqual(JSON.parse(JSON.stringify(expected)));
}

/** Moves control point 2 with the arrow keys and h with its slider: three undo steps away from the default. */
async function edit(page: Page): Promise<Design> {
  await controlPoint(page, 2).focus();
  await page.keyboard.press('Shift+ArrowUp');
  await expect.poll(async () => (await design(page)).points[1]).toEqual([1, 0.1]);
  await page.keyboard.press('ArrowRight');
  await expect.poll(async () => (await design(page)).points[1]).toEqual([1.01, 0.1]);
  await setSlider(page, 'h', 0.25);
  await expect.poll(async () => (await design(page)).scheme).toEqual({ family: 'pitolli', h: 0.25, N: 2, M: 3 });
  return design(page);
}

const button = (page: Page, name: string) => page.getByRole('button', { name, exact: true });

test('a reload restores exactly the edited design, and so does opening the page without a link', async ({ page, browser }) => {
  await openApp(page);
  const start = await design(page);
  const edited = await edit(page);
  expect(edited).not.toEqual(start);
  expect(edited.points[1]).toEqual([1.01, 0.1]);
  await autosaved(page, edited);
  // The link is rewritten at most every 250 ms, and a reload keeps the address it started from: a reload
  // sooner than that opens the older link (the autosave is then kept under Saved designs, with a notice).
  await expect.poll(() => page.evaluate(() => location.hash)).toBe(formatLink(edited));

  await page.reload();
  await expect(curve(page)).toHaveAttribute('d', /^M/);
  expect(await design(page)).toEqual(edited);

  // Opened without a fragment, only the autosave knows the design; without the autosave it is the default again.
  await page.goto('about:blank');
  await openApp(page);
  expect(await design(page)).toEqual(edited);
  const empty = await browser.newContext();
  const fresh = await empty.newPage();
  await openApp(fresh);
  expect(await design(fresh)).toEqual(start);
  await empty.close();
});

test('a share link wins over the autosave, says so, and keeps the autosave as a saved design', async ({ page }) => {
  await openApp(page);
  const edited = await edit(page);
  await autosaved(page, edited);

  // A fresh load, not a same-page fragment change.
  await page.goto('about:blank');
  await openApp(page, '#family=bspline&N=2&M=2&closed=1&pts=0,0;3,0;3,2;0,2');
  const linked = await design(page);
  expect(linked).toEqual({ scheme: { family: 'bspline', N: 2, M: 2 }, points: [[0, 0], [3, 0], [3, 2], [0, 2]], closed: true, ends: 'free', level: 'auto' });
  await expect(page.getByRole('status').filter({ hasText: "Opened the shared link; your autosaved design is still in Saved designs → 'Autosave'." })).toBeVisible();

  await button(page, 'Saved designs').click();
  await page.getByRole('button', { name: 'Open Autosave', exact: true }).click();
  await expect.poll(() => design(page)).toEqual(edited);
  // Opening is one undo step: Undo goes back to the link's design.
  await button(page, 'Undo').click();
  await expect.poll(() => design(page)).toEqual(linked);
});

test('Undo and Redo are disabled with nothing to undo or redo, and step through the edits', async ({ page }) => {
  await openApp(page);
  const start = await design(page);
  await expect(button(page, 'Undo')).toBeDisabled();
  await expect(button(page, 'Redo')).toBeDisabled();
  const edited = await edit(page);

  await expect(button(page, 'Undo')).toBeEnabled();
  for (let i = 0; i < 3; i++) await button(page, 'Undo').click();
  await expect.poll(() => design(page)).toEqual(start);
  await expect(button(page, 'Undo')).toBeDisabled();
  await expect(button(page, 'Redo')).toBeEnabled();
  for (let i = 0; i < 3; i++) await button(page, 'Redo').click();
  await expect.poll(() => design(page)).toEqual(edited);
  await expect(button(page, 'Redo')).toBeDisabled();
});

test('Saved designs saves, asks before replacing, opens, renames and deletes named designs', async ({ page }) => {
  await openApp(page);
  const start = await design(page);
  const dialog = page.getByRole('dialog', { name: 'Saved designs' });
  await button(page, 'Saved designs').click();
  await expect(dialog).toBeVisible();
  await expect(dialog.getByText('No saved designs yet.')).toBeVisible();
  await dialog.getByLabel('Name', { exact: true }).fill('Square one');
  await dialog.getByRole('button', { name: 'Save', exact: true }).click();
  await expect(dialog.getByText("Saved 'Square one'.")).toBeVisible();
  await dialog.getByRole('button', { name: 'Close', exact: true }).click();

  const edited = await edit(page);
  await button(page, 'Saved designs').click();
  await dialog.getByLabel('Name', { exact: true }).fill('Square one');
  await dialog.getByRole('button', { name: 'Save', exact: true }).click();
  await expect(dialog.getByText("A design named 'Square one' is already saved. Press Save again to replace it.")).toBeVisible();
  // Not replaced yet: opening it gives the start design.
  await dialog.getByRole('button', { name: 'Open Square one', exact: true }).click();
  await expect.poll(() => design(page)).toEqual(start);

  await button(page, 'Undo').click();
  await expect.poll(() => design(page)).toEqual(edited);
  await button(page, 'Saved designs').click();
  await dialog.getByRole('button', { name: 'Rename Square one', exact: true }).click();
  await dialog.getByLabel('New name for Square one', { exact: true }).fill('Start');
  await dialog.getByRole('button', { name: 'Rename', exact: true }).click();
  await expect(dialog.getByRole('button', { name: 'Open Start', exact: true })).toBeVisible();
  await expect(dialog.getByRole('button', { name: 'Open Square one', exact: true })).toHaveCount(0);

  await dialog.getByRole('button', { name: 'Delete Start', exact: true }).click();
  await expect(dialog.getByText('No saved designs yet.')).toBeVisible();
  const stored = await page.evaluate(() => JSON.parse(localStorage.getItem('ripplet/designs') ?? 'null'));
  expect(stored).toEqual({ format: 'ripplet/1', designs: [] });
  await page.keyboard.press('Escape');
  await expect(dialog).toBeHidden();
  expect(await design(page)).toEqual(edited);
});

test('Copy link puts the page address with the current design on the clipboard and says "Link copied"', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await openApp(page);
  await edit(page);
  await button(page, 'Copy link').click();
  await expect(page.getByRole('status').filter({ hasText: 'Link copied' })).toBeVisible();
  const copied = await page.evaluate(() => navigator.clipboard.readText());
  const url = new URL(copied);
  expect(url.pathname).toBe(new URL(page.url()).pathname);
  const params = new URLSearchParams(url.hash.slice(1));
  expect(params.get('h')).toBe('0.25');
  expect(params.get('pts')).toBe('0,0;1.01,0.1;0.5,0.6666666666666666;1,1;0,1');
});
