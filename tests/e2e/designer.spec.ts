import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { centreOf, controlPoint, openApp } from './app';

type XY = readonly [number, number];
const points = (page: Page): Promise<XY[]> => page.evaluate(() => (window as unknown as { ripplet: { state(): { design: { points: XY[] } } } }).ripplet.state().design.points);
const box = (page: Page, name: 'x' | 'y') => page.getByRole('spinbutton', { name, exact: true });
const undo = (page: Page) => page.getByRole('button', { name: 'Undo', exact: true });
const pointsTable = (page: Page) => page.getByRole('table', { name: 'Points' });

/** Dispatches a paste of `text` on an element, as the browser does for Ctrl+V with that text on the clipboard. */
async function paste(page: Page, selector: string, text: string): Promise<void> {
  await page.locator(selector).first().evaluate((node, data) => {
    const transfer = new DataTransfer();
    transfer.setData('text/plain', data);
    node.dispatchEvent(new ClipboardEvent('paste', { clipboardData: transfer, bubbles: true, cancelable: true }));
  }, text);
}

test('typed coordinates move the selected point on Enter, as one undo step; Escape puts them back', async ({ page }) => {
  await openApp(page);
  await expect(box(page, 'x')).toBeDisabled();
  await controlPoint(page, 2).click();
  await expect(box(page, 'x')).toHaveValue('1');
  await expect(box(page, 'y')).toHaveValue('0');

  await box(page, 'x').fill('0.25');
  await box(page, 'y').fill('-0.5');
  // Nothing changes while typing.
  expect((await points(page))[1]).toEqual([1, 0]);
  await box(page, 'y').press('Enter');
  await expect.poll(async () => (await points(page))[1]).toEqual([0.25, -0.5]);
  await expect(controlPoint(page, 2)).toHaveAccessibleName('Control point 2 at (0.25, -0.5)');

  // Escape restores the typed box to the point's value and changes nothing.
  await box(page, 'x').fill('9');
  await box(page, 'x').press('Escape');
  await expect(box(page, 'x')).toHaveValue('0.25');
  expect((await points(page))[1]).toEqual([0.25, -0.5]);

  // Both boxes went in as one step: one Ctrl+Z, pressed in the box, restores the point.
  await box(page, 'x').press('Control+z');
  await expect.poll(async () => (await points(page))[1]).toEqual([1, 0]);
  await expect(box(page, 'x')).toHaveValue('1');
  await expect(undo(page)).toBeDisabled();
  await box(page, 'x').press('Control+Shift+z');
  await expect.poll(async () => (await points(page))[1]).toEqual([0.25, -0.5]);
});

test('pasting CSV into the Points table replaces the points; a bad line is named and nothing changes', async ({ page }) => {
  await openApp(page);
  const table = pointsTable(page);
  await expect(table.getByRole('row')).toHaveCount(6);

  await paste(page, 'table.points-table', '0,0\n2,0\nnot a point\n2,2\n0,2');
  await expect(page.getByRole('alert').filter({ hasText: 'Line 3' })).toContainText("Line 3: 'not a point' has 3 values");
  await expect(page.getByRole('alert').filter({ hasText: 'Line 3' })).toContainText('Nothing was changed');
  expect(await points(page)).toEqual([[0, 0], [1, 0], [0.5, 2 / 3], [1, 1], [0, 1]]);

  // Tab-separated, as copied from a spreadsheet, with a header row.
  await paste(page, 'table.points-table', 'x\ty\n0\t0\n2\t0\n2\t2\n0\t2\n');
  await expect.poll(() => points(page)).toEqual([[0, 0], [2, 0], [2, 2], [0, 2]]);
  await expect(table.getByRole('row')).toHaveCount(5);
  await expect(page.getByRole('status').filter({ hasText: 'Set 4 points' })).toBeVisible();
  await expect(page.getByRole('alert').filter({ hasText: 'Line 3' })).toHaveCount(0);
  await undo(page).click();
  await expect.poll(async () => (await points(page)).length).toBe(5);
});

test('a real Ctrl+V into the focused Points table pastes the clipboard', async ({ page, context }) => {
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await openApp(page);
  await page.evaluate(() => navigator.clipboard.writeText('0,0\n3,0\n3,3\n0,3'));
  await pointsTable(page).focus();
  await page.keyboard.press('Control+V');
  await expect.poll(() => points(page)).toEqual([[0, 0], [3, 0], [3, 3], [0, 3]]);
});

test('the Points table edits a cell on Enter, reorders with Move up, and selects the point of the row', async ({ page }) => {
  await openApp(page);
  const cell = page.getByRole('spinbutton', { name: 'Point 3 ordinate', exact: true });
  await cell.fill('0.4');
  await cell.press('Enter');
  await expect.poll(async () => (await points(page))[2]).toEqual([0.5, 0.4]);
  // Focusing the row selected its point: the x and y boxes show it.
  await expect(box(page, 'y')).toHaveValue('0.4');

  await page.getByRole('button', { name: 'Move point 3 up', exact: true }).click();
  await expect.poll(async () => (await points(page)).slice(1, 3)).toEqual([[0.5, 0.4], [1, 0]]);
  await expect(page.getByRole('button', { name: 'Move point 2 up', exact: true })).toBeFocused();
  await undo(page).click();
  await expect.poll(async () => (await points(page)).slice(1, 3)).toEqual([[1, 0], [0.5, 0.4]]);
});

test('an SVG path pasted as text gives the polygon; a curve in it is kept to fit a polygon to', async ({ page }) => {
  await openApp(page);
  const text = page.getByLabel('Points as text', { exact: false });
  const set = page.getByRole('button', { name: 'Set points', exact: true });
  await text.fill('M 0 0 C 1 1 2 2 3 3 Z');
  await set.click();
  await expect(page.getByRole('status').filter({ hasText: 'one subpath with curves' })).toContainText('Fit control polygon');
  await expect(page.getByRole('heading', { name: 'Imported path', exact: true })).toBeVisible();
  expect(await points(page)).toHaveLength(5);

  // Relative commands, H and V; SVG's y points down, so y is mirrored within the path's y range [10, 30]
  // (40 − y): the polygon looks as the SVG draws it and keeps its numbers.
  await text.fill('m 10 10 h 20 v 20 l -20 0 z');
  await set.click();
  await expect.poll(() => points(page)).toEqual([[10, 30], [30, 30], [30, 10], [10, 10]]);
});

test('an SVG file, such as Ripplet’s own export, gives its control polygon back', async ({ page }) => {
  await openApp(page);
  const exported = page.waitForEvent('download');
  await page.getByRole('button', { name: 'Export SVG', exact: true }).click();
  const file = await (await exported).path();
  await page.getByRole('button', { name: 'Set points', exact: true }).waitFor();
  // Change the design, then import the file: the polygon comes back as it was.
  await page.getByLabel('Points as text', { exact: false }).fill('0,0\n1,0\n1,1');
  await page.getByRole('button', { name: 'Set points', exact: true }).click();
  await expect.poll(async () => (await points(page)).length).toBe(3);
  await page.locator('.points-card input[type=file]').setInputFiles(file);
  await expect.poll(() => points(page)).toEqual([[0, 0], [1, 0], [0.5, 0.6667], [1, 1], [0, 1]]);
  await expect(page.getByRole('status').filter({ hasText: 'the SVG file' })).toContainText('path 1 of 2) (closed)');
});

test('with Snap to grid a dragged point lands on the grid, and Alt places it freely', async ({ page }) => {
  await openApp(page);
  await page.getByRole('checkbox', { name: 'Snap to grid', exact: true }).check();
  await expect(page.getByRole('checkbox', { name: 'Grid', exact: true })).toBeChecked();
  const grid = page.locator('svg.editor-canvas g.grid');
  await expect(grid).toBeVisible();
  const step = Number(await grid.getAttribute('data-step'));
  expect([0.05, 0.1, 0.2, 0.5]).toContain(step);
  // The grid's labels show the axis values.
  await expect(grid.locator('text', { hasText: /^0\.5$/ }).first()).toBeAttached();

  const drag = async (k: number, dx: number, dy: number, alt = false) => {
    const [sx, sy] = await centreOf(controlPoint(page, k));
    await page.mouse.move(sx, sy);
    if (alt) await page.keyboard.down('Alt');
    await page.mouse.down();
    await page.mouse.move(sx + dx / 2, sy + dy / 2, { steps: 3 });
    await page.mouse.move(sx + dx, sy + dy, { steps: 3 });
    await page.mouse.up();
    if (alt) await page.keyboard.up('Alt');
  };
  const onGrid = (v: number) => Math.abs(v / step - Math.round(v / step)) < 1e-9;
  await drag(3, 37, -23);
  await expect.poll(async () => (await points(page))[2]).not.toEqual([0.5, 2 / 3]);
  const [x, y] = (await points(page))[2]!;
  expect(onGrid(x) && onGrid(y), `(${x}, ${y}) on the ${step} grid`).toBe(true);

  await drag(3, 13, 7, true);
  await expect.poll(async () => (await points(page))[2]).not.toEqual([x, y]);
  const free = (await points(page))[2]!;
  expect(onGrid(free[0]) && onGrid(free[1])).toBe(false);

  // An inserted point snaps too.
  const editor = (await page.locator('svg.editor-canvas').boundingBox())!;
  await page.mouse.dblclick(editor.x + editor.width * 0.63, editor.y + editor.height * 0.29);
  await expect.poll(async () => (await points(page)).length).toBe(6);
  const inserted = (await points(page)).find((p) => !onGrid(p[0]) || !onGrid(p[1]));
  expect(inserted, 'only the Alt-dragged point is off the grid').toEqual(free);
});

test('hovering near the curve reads t, γ(t) and κ(t), with markers on the curve and on φ', async ({ page }) => {
  await openApp(page);
  const readout = page.locator('.hover-readout');
  await expect(readout).toBeHidden();
  // The curve's first drawn point is γ(0) on a closed curve.
  const first = await page.locator('svg[aria-label="Curve editor"] path.curve').evaluate((path) => {
    const p = (path as SVGPathElement).getPointAtLength(0);
    const m = (path as SVGGraphicsElement).getScreenCTM()!;
    return [m.a * p.x + m.c * p.y + m.e, m.b * p.x + m.d * p.y + m.f] as const;
  });
  await page.mouse.move(first[0], first[1]);
  await expect(readout).toBeVisible();
  await expect(readout).toContainText(/^t = 0 · γ\(t\) = \(-?[\d.]+, -?[\d.]+\) · κ\(t\) = -?[\d.e+-]+$/);
  await expect(page.locator('svg.editor-canvas .readout-marker')).toBeVisible();
  // Pitolli N = 2, M = 3 has support [0, 3]: γ(0) takes φ at x = 0, 1, 2 and 3.
  await expect(page.locator('.phi-markers .phi-mark')).toHaveCount(4);

  // Far from the curve there is nothing to read.
  const editor = await page.locator('svg.editor-canvas').boundingBox();
  await page.mouse.move(editor!.x + editor!.width / 2, editor!.y + editor!.height / 2);
  await expect(readout).toBeHidden();
  await expect(page.locator('.phi-markers .phi-mark')).toHaveCount(0);
});
