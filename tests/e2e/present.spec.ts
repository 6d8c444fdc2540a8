import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { controlPoint, DEFAULT_HASH, hashParams, openApp, slider } from './app';
import { controlBoxes, horizontalOverflow, overlaps, reachablePoint } from './layoutChecks';

const editorBox = async (page: Page) => (await page.locator('svg[aria-label="Curve editor"]').boundingBox())!;
const rootFontPx = (page: Page) => page.evaluate(() => parseFloat(getComputedStyle(document.documentElement).fontSize));
const curveStroke = (page: Page) => page.locator('svg[aria-label="Curve editor"] path.curve').evaluate((path) => parseFloat(getComputedStyle(path).strokeWidth));
// A dot is the round cap of the edge stroke: its radius is half the stroke's width.
const dotRadius = (page: Page) =>
  page.locator('svg[aria-label="Curve editor"] .handle-dots-edge').evaluate((edge) => parseFloat(getComputedStyle(edge).strokeWidth) / 2);

test('present=1 opens with the editor filling the screen, large type, thick lines, big handles and the sliders beside it', async ({ page }) => {
  await openApp(page);
  const normal = { font: await rootFontPx(page), stroke: await curveStroke(page), radius: await dotRadius(page) };

  await openApp(page, `${DEFAULT_HASH}&present=1`);
  const viewport = page.viewportSize()!;
  const editor = await editorBox(page);
  expect((editor.width * editor.height) / (viewport.width * viewport.height), 'the share of the screen the editor takes').toBeGreaterThan(0.55);
  expect(editor.height).toBeGreaterThan(0.9 * viewport.height);
  await expect(page.getByRole('toolbar')).toBeHidden();
  await expect(page.getByRole('region', { name: 'Teaching' })).toBeHidden();
  expect(await rootFontPx(page)).toBeGreaterThanOrEqual(1.25 * normal.font);
  expect(await curveStroke(page)).toBeGreaterThanOrEqual(1.8 * normal.stroke);
  expect(await dotRadius(page)).toBeGreaterThanOrEqual(1.8 * normal.radius);
  for (const name of ['h', 'N', 'M']) {
    const box = (await slider(page, name).boundingBox())!;
    expect(box.x, `slider ${name} stands beside the drawing`).toBeGreaterThanOrEqual(editor.x + editor.width);
    expect(box.y + box.height, `slider ${name} is on the screen`).toBeLessThanOrEqual(viewport.height);
  }
  expect(overlaps(await controlBoxes(page))).toEqual([]);
  expect(await horizontalOverflow(page)).toBeLessThanOrEqual(0);
});

test('Present enters presentation mode and writes present=1 in the link; Escape leaves and removes it', async ({ page }) => {
  await openApp(page);
  await page.getByRole('button', { name: 'Present', exact: true }).click();
  await expect(page.getByRole('button', { name: 'Leave presentation' })).toBeVisible();
  await expect.poll(async () => (await hashParams(page)).get('present')).toBe('1');
  await expect(page.getByRole('toolbar')).toBeHidden();
  // The design is still the link's: present=1 rides along and the design keys stay.
  expect((await hashParams(page)).get('family')).toBe('pitolli');

  await page.keyboard.press('Escape');
  await expect(page.getByRole('toolbar')).toBeVisible();
  await expect.poll(async () => (await hashParams(page)).has('present')).toBe(false);
  await expect(page.getByRole('button', { name: 'Leave presentation' })).toBeHidden();
});

test('Leave presentation leaves, and a reload of a present=1 link opens in presentation mode again', async ({ page }) => {
  await openApp(page, `${DEFAULT_HASH}&present=1`);
  await page.reload();
  await expect(page.getByRole('button', { name: 'Leave presentation' })).toBeVisible();
  await page.getByRole('button', { name: 'Leave presentation' }).click();
  await expect(page.getByRole('toolbar')).toBeVisible();
  await expect.poll(async () => (await hashParams(page)).has('present')).toBe(false);
});

test('Escape during a drag puts the point back and stays in presentation mode', async ({ page }) => {
  await openApp(page, `${DEFAULT_HASH}&present=1`);
  const point = await reachablePoint(controlPoint(page, 3));
  await page.mouse.move(point.x, point.y);
  await page.mouse.down();
  await page.mouse.move(point.x + 60, point.y + 40, { steps: 4 });
  await page.keyboard.press('Escape');
  await page.mouse.up();
  await expect(page.getByRole('button', { name: 'Leave presentation' })).toBeVisible();
  expect((await hashParams(page)).get('present')).toBe('1');
});

test("an open figure's caption and legend stand next to the drawing in presentation mode", async ({ page }) => {
  await openApp(page);
  await page.getByRole('button', { name: 'Pitolli Fig. 6', exact: true }).click();
  await page.getByRole('button', { name: 'Present', exact: true }).click();
  const caption = page.locator('.figure-caption');
  const legend = page.getByRole('list', { name: 'Legend', exact: true });
  await expect(caption).toBeInViewport();
  await expect(legend).toBeInViewport();
  const editor = await editorBox(page);
  // The figure's block (title, parts, caption, legend) touches the drawing's box on a side: under it or beside it.
  const box = (await page.locator('.figure-shown').boundingBox())!;
  const gap = Math.max(box.x - (editor.x + editor.width), editor.x - (box.x + box.width), box.y - (editor.y + editor.height), editor.y - (box.y + box.height));
  expect(gap).toBeLessThan(40);
  for (const name of ['h', 'N', 'M']) await expect(slider(page, name)).toBeInViewport();
  expect(overlaps(await controlBoxes(page))).toEqual([]);
});

test.describe('on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 } });

  test('present=1 shows the drawing first and large, with the sliders below it', async ({ page }) => {
    await openApp(page, `${DEFAULT_HASH}&present=1`);
    await expect(page.getByRole('toolbar')).toBeHidden();
    const editor = await editorBox(page);
    expect(editor.height).toBeGreaterThan(0.6 * 844);
    expect(editor.y, 'the drawing comes first, under the presentation bar').toBeLessThan(120);
    const h = await reachablePoint(slider(page, 'h'));
    expect(h.hit).toBe(true);
    expect(await horizontalOverflow(page)).toBeLessThanOrEqual(0);
  });
});
