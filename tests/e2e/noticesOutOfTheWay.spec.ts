import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { DEFAULT_HASH, controlPoint, hashParams, openApp, settled } from './app';

/** Notices never take the drawing: the pointer goes through them, errors go when their control next succeeds, info leaves. */

const notices = (page: Page) => page.locator('.notice');
const box = (page: Page, name: 'x' | 'y') => page.getByRole('spinbutton', { name, exact: true });

/** A link whose figure does not exist: it opens the design, with a warning notice that stays until dismissed. */
const WARNING_LINK = `${DEFAULT_HASH}&fig=pitolli-99`;

/** Whether a pointer at the centre of each control point would hit that point's handle. */
const handlesHit = (page: Page): Promise<boolean[]> =>
  page.evaluate(() =>
    [...document.querySelectorAll<SVGElement>('svg[aria-label="Curve editor"] .handle[data-index]')].map((handle) => {
      const r = handle.getBoundingClientRect();
      return document.elementFromPoint(r.x + r.width / 2, r.y + r.height / 2)?.closest('.handle') === handle;
    }),
  );

for (const viewport of [{ width: 1280, height: 720 }, { width: 1280, height: 800 }, { width: 820, height: 1180 }, { width: 390, height: 844 }]) {
  test(`at ${viewport.width} × ${viewport.height} a warning stands clear of the drawing: every point can be hit and dragged, and the notice keeps its Dismiss button`, async ({ page }) => {
    await page.setViewportSize(viewport);
    await openApp(page, WARNING_LINK);
    const notice = notices(page).first();
    await expect(notice).toContainText("'pitolli-99', which does not exist");
    const under = (await notice.boundingBox())!;
    const drawing = (await page.locator('svg[aria-label="Curve editor"]').boundingBox())!;
    const apart = under.y >= drawing.y + drawing.height || under.y + under.height <= drawing.y
      || under.x >= drawing.x + drawing.width || under.x + under.width <= drawing.x;
    expect(apart, `the notice ${JSON.stringify(under)} is clear of the drawing ${JSON.stringify(drawing)}`).toBe(true);
    expect(await handlesHit(page)).toEqual([true, true, true, true, true]);

    const point = (await controlPoint(page, 2).boundingBox())!;
    const [x, y] = [point.x + point.width / 2, point.y + point.height / 2];
    const before = (await hashParams(page)).get('pts');
    await page.mouse.move(x, y);
    await page.mouse.down();
    await page.mouse.move(x - 60, y - 80, { steps: 5 });
    await page.mouse.up();
    await expect.poll(async () => (await hashParams(page)).get('pts')).not.toBe(before);
    await expect(notice).toBeVisible();
    await notice.getByRole('button', { name: 'Dismiss' }).click();
    await expect(notices(page)).toHaveCount(0);
  });
}

test('"x was not changed" goes when x is next changed, and not before', async ({ page }) => {
  await openApp(page);
  await controlPoint(page, 3).click();
  await box(page, 'x').fill('');
  await box(page, 'x').press('Enter');
  const error = page.getByRole('alert').getByText('x was not changed');
  await expect(error).toBeVisible();
  // Something else succeeding leaves it.
  await page.getByRole('checkbox', { name: 'Show level polygons' }).check();
  await expect(error).toBeVisible();
  await box(page, 'x').fill('0.4');
  await box(page, 'x').press('Enter');
  await expect(error).toBeHidden();
  await expect(notices(page)).toHaveCount(0);
});

test('an info notice leaves by itself after a few seconds, and stays while the pointer rests on it', async ({ page }) => {
  // The page's clock is run on by hand: the notice's seven seconds pass at once.
  await page.clock.install();
  await openApp(page, '#fig=pitolli-2');
  // Another family closes the B-spline figure, and an info notice says so.
  await page.getByRole('combobox', { name: 'Scheme', exact: true }).selectOption({ label: 'Pitolli h-family' });
  const info = page.locator('.notice-info').first();
  await expect(info).toBeVisible();
  const box = (await info.boundingBox())!;
  await page.mouse.move(box.x + box.width / 3, box.y + box.height / 2);
  // Paused: still there after the 7 s it would otherwise have.
  await page.clock.runFor(8_000);
  await expect(info).toBeVisible();
  await page.mouse.move(5, 5);
  await page.clock.runFor(7_500);
  await expect(info).toBeHidden();
});

test('in an 800 × 450 embed a notice changes nothing of the layout', async ({ page }) => {
  await page.setViewportSize({ width: 800, height: 450 });
  await openApp(page, '#fig=pitolli-6&embed=1');
  const editors = () => page.locator('svg.editor-canvas').evaluateAll((svgs) => svgs.map((svg) => { const r = svg.getBoundingClientRect(); return [Math.round(r.x), Math.round(r.y), Math.round(r.width), Math.round(r.height)]; }));
  await expect.poll(async () => (await editors()).length).toBe(2);
  await settled(page);
  const before = await editors();
  expect(before[0]![3]).toBeGreaterThan(150);
  // The link is written once the page is idle: until then it holds no h to spoil.
  await expect.poll(() => page.evaluate(() => location.hash)).toMatch(/(^|&|#)h=/);
  const hash = await page.evaluate(() => location.hash);
  // A link that cannot be read: an error notice, and the design and its figure stay as they were.
  await page.evaluate((h) => { location.hash = h.replace(/(^|&|#)h=[^&]*/, '$1h=abc'); }, hash);
  await expect(page.getByRole('alert').filter({ hasText: "h must be a finite number, got 'abc'" })).toBeVisible();
  await expect(page.locator('.notice:visible')).toHaveCount(1);
  expect(await editors()).toEqual(before);
  expect(await handlesHit(page)).toEqual([true, true, true, true, true]);
});
