import { readFile } from 'node:fs/promises';
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { controlPoint, openApp } from './app';

type XY = readonly [number, number];
const points = (page: Page): Promise<XY[]> => page.evaluate(() => (window as unknown as { ripplet: { state(): { design: { points: XY[] } } } }).ripplet.state().design.points);
const hints = (page: Page) => page.getByRole('list', { name: 'Hints' }).getByRole('listitem');

test('"?" opens the Keyboard shortcuts dialog, which lists the shortcuts; Escape closes it', async ({ page }) => {
  await openApp(page);
  const dialog = page.getByRole('dialog', { name: 'Keyboard shortcuts' });
  await expect(dialog).toBeHidden();
  await page.keyboard.press('?');
  await expect(dialog).toBeVisible();
  for (const text of ['Undo', 'Redo', 'Insert a point after the focused one', 'Remove the focused point', 'do not snap to the grid', 'Show these shortcuts']) {
    await expect(dialog).toContainText(text);
  }
  await page.keyboard.press('Escape');
  await expect(dialog).toBeHidden();

  // Typed into a number box, "?" is just a character.
  await controlPoint(page, 1).click();
  await page.getByRole('spinbutton', { name: 'x', exact: true }).press('?');
  await expect(dialog).toBeHidden();
  // The ? button opens it too, for a pointer or a finger.
  const button = page.getByRole('button', { name: '?', exact: true });
  await expect(button).toHaveAccessibleDescription('Keyboard shortcuts (?)');
  await button.click();
  await expect(dialog).toBeVisible();
});

test('Insert adds a point after the focused one; names hold coordinates and moves are announced', async ({ page }) => {
  await openApp(page);
  const second = controlPoint(page, 2);
  await expect(second).toHaveAccessibleName('Control point 2 at (1, 0)');
  await expect(controlPoint(page, 3)).toHaveAccessibleName('Control point 3 at (0.5, 0.6667)');
  await second.focus();
  await page.keyboard.press('Insert');
  await expect.poll(() => points(page)).toEqual([[0, 0], [1, 0], [0.75, 0.3333], [0.5, 2 / 3], [1, 1], [0, 1]]);
  // Focus moves to the new point, so that a second Insert adds after it.
  await expect(controlPoint(page, 3)).toBeFocused();
  await expect(controlPoint(page, 3)).toHaveAccessibleName('Control point 3 at (0.75, 0.3333)');
  const live = page.locator('[aria-live="polite"]').filter({ hasText: 'Point' });
  await expect(live).toHaveText('Point 3 inserted at (0.75, 0.3333)');
  await page.keyboard.press('ArrowUp');
  await expect(live).toHaveText('Point 3 moved to (0.75, 0.3433)');
  await page.keyboard.press('i');
  await expect.poll(async () => (await points(page)).length).toBe(7);
});

test('a first visit shows three hints, each dismissed for good; an embedded page shows none', async ({ page }) => {
  await openApp(page);
  await expect(hints(page)).toHaveCount(3);
  await expect(hints(page).nth(0)).toContainText('Drag a point');
  await expect(hints(page).nth(1)).toContainText('Move h');
  await expect(hints(page).nth(2)).toContainText('Open a figure');
  // In the page's flow, above the drawing: no hint covers a control point.
  const editor = await page.locator('svg.editor-canvas').boundingBox();
  const list = await page.getByRole('list', { name: 'Hints' }).boundingBox();
  expect(list!.y + list!.height).toBeLessThanOrEqual(editor!.y + 0.5);

  await page.getByRole('button', { name: 'Dismiss hint: move h', exact: true }).click();
  await expect(hints(page)).toHaveCount(2);
  await page.reload();
  await expect(page.locator('path.curve')).toHaveAttribute('d', /^M/);
  await expect(hints(page)).toHaveCount(2);
  await expect(page.getByText('Move h to change')).toHaveCount(0);

  await page.getByRole('button', { name: 'Dismiss hint: drag a point', exact: true }).click();
  await page.getByRole('button', { name: 'Dismiss hint: open a figure', exact: true }).click();
  await expect(page.getByRole('list', { name: 'Hints' })).toBeHidden();
  await page.reload();
  await expect(page.locator('path.curve')).toHaveAttribute('d', /^M/);
  await expect(page.getByRole('list', { name: 'Hints' })).toBeHidden();
});

test('no hints inside an iframe or with embed=1', async ({ page, baseURL }) => {
  await page.goto(`./#embed=1`);
  await expect(page.locator('path.curve')).toHaveAttribute('d', /^M/);
  await expect(page.getByRole('list', { name: 'Hints' })).toBeHidden();

  const host = await page.context().newPage();
  await host.setContent(`<iframe src="${baseURL}" width="800" height="450"></iframe>`);
  const frame = host.frameLocator('iframe');
  await expect(frame.locator('path.curve')).toHaveAttribute('d', /^M/);
  await expect(frame.getByRole('list', { name: 'Hints' })).toBeHidden();
  await host.close();
});

test('presentation mode leaves the x and y boxes and Grid off the drawing; leaving brings them back', async ({ page }) => {
  await openApp(page, '#present=1');
  await expect(page.getByRole('button', { name: 'Leave presentation', exact: true })).toBeVisible();
  await expect(page.getByRole('spinbutton', { name: 'x', exact: true })).toBeHidden();
  await expect(page.getByRole('checkbox', { name: 'Grid', exact: true })).toBeHidden();
  // "?" still opens the shortcuts from the keyboard.
  await page.keyboard.press('?');
  await expect(page.getByRole('dialog', { name: 'Keyboard shortcuts' })).toBeVisible();
  await page.keyboard.press('Escape');
  await page.getByRole('button', { name: 'Leave presentation', exact: true }).click();
  await expect(page.getByRole('checkbox', { name: 'Grid', exact: true })).toBeVisible();
});

test('"Record video" plays the iterations and saves a non-empty WebM, with a progress bar and Stop', async ({ page }) => {
  await openApp(page);
  await page.getByRole('checkbox', { name: 'Include φ and mask charts', exact: true }).check();
  const download = page.waitForEvent('download', { timeout: 20_000 });
  await page.getByRole('button', { name: 'Record video', exact: true }).click();
  await expect(page.getByRole('progressbar', { name: 'Recording progress' })).toBeVisible();
  await expect(page.getByRole('button', { name: 'Stop', exact: true })).toBeVisible();
  // Recording started Play, which shows the levels one after the other.
  await expect(page.getByRole('button', { name: 'Pause', exact: true })).toBeVisible();
  const file = await download;
  expect(file.suggestedFilename()).toBe('ripplet-pitolli-h0.5-N2-M3.webm');
  const bytes = await readFile((await file.path())!);
  expect(bytes.length).toBeGreaterThan(1000);
  // A WebM file is an EBML document: it starts with the EBML magic number.
  expect([...bytes.subarray(0, 4)]).toEqual([0x1a, 0x45, 0xdf, 0xa3]);
  await expect(page.getByRole('button', { name: 'Stop', exact: true })).toBeHidden();
  await expect(page.getByRole('button', { name: 'Play', exact: true })).toBeVisible();
});

test('Stop ends a recording of Sweep h early and saves what was recorded', async ({ page }) => {
  await openApp(page);
  await page.getByRole('button', { name: 'Sweep h', exact: true }).click();
  const download = page.waitForEvent('download');
  await page.getByRole('button', { name: 'Record video', exact: true }).click();
  await expect(page.getByRole('status').filter({ hasText: 'Recording the sweep of h' })).toBeVisible();
  // Some of the sweep is recorded before Stop: its progress bar has moved.
  await expect.poll(() => page.locator('progress:visible').evaluate((bar) => (bar as HTMLProgressElement).value)).toBeGreaterThan(0.1);
  await page.getByRole('button', { name: 'Stop', exact: true }).click();
  const bytes = await readFile((await (await download).path())!);
  expect(bytes.length).toBeGreaterThan(0);
});

test('without MediaRecorder, Record video says the browser cannot record', async ({ page }) => {
  await page.addInitScript(() => {
    delete (window as { MediaRecorder?: unknown }).MediaRecorder;
  });
  await openApp(page);
  await expect(page.getByRole('button', { name: 'Record video', exact: true })).toBeDisabled();
  await expect(page.getByText('This browser cannot record video: it has no MediaRecorder.')).toBeVisible();
});

test('a saved design shows its thumbnail in Saved designs', async ({ page }) => {
  await openApp(page);
  await page.getByRole('button', { name: 'Saved designs', exact: true }).click();
  const dialog = page.getByRole('dialog', { name: 'Saved designs' });
  await dialog.getByLabel('Name', { exact: true }).fill('Square');
  await dialog.getByRole('button', { name: 'Save', exact: true }).click();
  const thumbnail = dialog.getByRole('img', { name: 'Thumbnail of Square' });
  await expect(thumbnail).toBeVisible();
  // The snapshot draws the polygon and its limit curve.
  await expect(thumbnail.locator('path.thumbnail-polygon')).toHaveAttribute('d', /^M0,0L1,0L0\.5,-0\.666+7?L1,-1L0,-1Z$/);
  await expect(thumbnail.locator('path.thumbnail-curve')).toHaveAttribute('d', /^M.*Z$/);
});
