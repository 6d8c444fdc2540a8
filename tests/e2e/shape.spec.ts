import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { dataToPage, openApp, type XY } from './app';

const editor = (page: Page) => page.locator('svg[aria-label="Curve editor"]');
const count = (page: Page, name: string) => page.getByRole('status', { name, exact: true });
const shapeLine = (page: Page) =>
  page.evaluate(() => (window as unknown as { ripplet: { state(): { teach: { shape: { line: { from: XY; to: XY } | null } } } } }).ripplet.state().teach.shape.line);

/** Drags with the mouse between two points given in data coordinates. */
async function dragData(page: Page, from: XY, to: XY, finish = true): Promise<void> {
  await editor(page).scrollIntoViewIfNeeded();
  const [ax, ay] = await dataToPage(page, from);
  const [bx, by] = await dataToPage(page, to);
  await page.mouse.move(ax, ay);
  await page.mouse.down();
  await page.mouse.move((ax + bx) / 2, (ay + by) / 2, { steps: 4 });
  await page.mouse.move(bx, by, { steps: 4 });
  if (finish) await page.mouse.up();
}

test('a line drawn on the default scene crosses the curve no more often than the polygon', async ({ page }) => {
  await openApp(page);
  const toggle = page.getByRole('button', { name: 'Line tool', exact: true });
  await toggle.click();
  await expect(toggle).toHaveAttribute('aria-pressed', 'true');

  // x = 0.8 passes the vertices at x = 0, 1, 0.5, 1, 0 of Π_c: S⁻ of (−, +, −, +, −) around the polygon is 4.
  await dragData(page, [0.8, -0.06], [0.8, 1.06]);
  const line = await shapeLine(page);
  expect(line).not.toBeNull();
  expect(Math.abs(line!.from[0] - 0.8)).toBeLessThan(0.01);
  expect(Math.abs(line!.to[1] - 1.06)).toBeLessThan(0.01);

  await expect(count(page, 'Polygon crossings')).toHaveText('4');
  const curveCrossings = Number(await count(page, 'Curve crossings').textContent());
  expect(curveCrossings).toBeLessThanOrEqual(4);
  expect(curveCrossings % 2).toBe(0);
  expect(curveCrossings).toBeGreaterThan(0);
  await expect(page.getByText(/never crosses a line more often than its polygon/)).toBeVisible();

  // The line is kept in data coordinates: after zooming out its start is still over the same data point.
  const start = page.getByLabel('Line start', { exact: true });
  await editor(page).hover();
  await page.mouse.wheel(0, 200);
  await expect.poll(async () => {
    const box = (await start.boundingBox())!;
    const [x, y] = await dataToPage(page, line!.from);
    return Math.hypot(box.x + box.width / 2 - x, box.y + box.height / 2 - y);
  }).toBeLessThan(1.5);

  // Its ends can be dragged afterwards.
  const end = page.getByLabel('Line end', { exact: true });
  const box = (await end.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  const [tx, ty] = await dataToPage(page, [1.1, 0.5]);
  await page.mouse.move(tx, ty, { steps: 5 });
  await page.mouse.up();
  await expect.poll(async () => (await shapeLine(page))!.to[0]).toBeCloseTo(1.1, 1);

  // Escape in the middle of drawing a new line brings the old one back.
  const before = await shapeLine(page);
  await dragData(page, [-0.05, -0.1], [1.1, 1.1], false);
  expect((await shapeLine(page))!.from[0]).toBeCloseTo(-0.05, 1);
  await page.keyboard.press('Escape');
  await page.mouse.up();
  expect(await shapeLine(page)).toEqual(before);
});

test('the curvature comb toggles on the editor, with a κ(t) plot and a C⁰ note for φ_{h,2,2}', async ({ page }) => {
  await openApp(page, '#family=pitolli&h=0.5&N=2&M=2&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1');
  const comb = page.getByRole('checkbox', { name: 'Curvature comb', exact: true });
  const teeth = editor(page).locator('.comb-teeth');
  const plot = page.getByRole('img', { name: 'Curvature plot', exact: true });
  await expect(plot).toBeHidden();
  await comb.check();
  await expect(teeth).toHaveAttribute('d', /^M/);
  await expect(teeth).toBeVisible();
  await expect(plot).toBeVisible();
  await expect(plot.locator('.kappa-line')).toHaveAttribute('d', /^M/);
  await expect(page.getByText(/only C⁰/)).toBeVisible();
  await comb.uncheck();
  await expect(teeth).toBeHidden();
  await expect(plot).toBeHidden();
});

test('a convex polygon link says convex for the polygon and the curve; Π_c is not convex', async ({ page }) => {
  await openApp(page, '#family=pitolli&h=0.5&N=2&M=3&closed=1&pts=0,0;1,0;1.5,0.5;1,1;0,1');
  await expect(page.getByRole('status', { name: 'Polygon convexity', exact: true })).toHaveText('Polygon: convex');
  await expect(page.getByRole('status', { name: 'Curve convexity', exact: true })).toHaveText('Curve: convex');
  await openApp(page, '#family=pitolli&h=0.5&N=2&M=3&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1');
  await expect(page.getByRole('status', { name: 'Polygon convexity', exact: true })).toHaveText('Polygon: not convex');
});
