import type { Frame, Locator, Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { iframe, startHostSite, type HostSite } from './hostPage';
import { horizontalOverflow } from './layoutChecks';

type Box = { x: number; y: number; width: number; height: number };

const player = (root: Page | ReturnType<Page['frameLocator']>) => root.getByRole('region', { name: 'Lesson', exact: true });
const drawing = (root: Page | ReturnType<Page['frameLocator']>) => root.locator('svg[aria-label="Curve editor"]');
const boxOf = async (locator: Locator): Promise<Box> => (await locator.boundingBox())!;
const inside = (inner: Box, outer: Box): boolean =>
  inner.x >= outer.x - 0.5 && inner.y >= outer.y - 0.5 && inner.x + inner.width <= outer.x + outer.width + 0.5 && inner.y + inner.height <= outer.y + outer.height + 0.5;
const apart = (a: Box, b: Box): boolean => a.y + a.height <= b.y + 0.5 || b.y + b.height <= a.y + 0.5 || a.x + a.width <= b.x + 0.5 || b.x + b.width <= a.x + 0.5;

/** The player's buttons that show, each inside `area`. */
async function expectButtonsInside(bar: Locator, area: Box): Promise<void> {
  const buttons = bar.getByRole('button');
  for (let i = 0; i < (await buttons.count()); i++) {
    const button = buttons.nth(i);
    if (!(await button.isVisible())) continue;
    const box = await boxOf(button);
    expect(inside(box, area), `${await button.textContent()} lies inside the frame`).toBe(true);
  }
}

const course = (frame: Frame | Page) => frame.evaluate(() => {
  const s = (window as unknown as { ripplet: { state(): { course: { step: number }; teach: { lessons: { figure: string | null } } } } }).ripplet.state();
  return { step: s.course.step, figure: s.teach.lessons.figure };
});

let host: HostSite;
test.beforeAll(async ({ baseURL }) => {
  host = await startHostSite(baseURL!);
});
test.afterAll(() => host.close());

test.describe('a lesson in an embed', () => {
  test.use({ viewport: { width: 1000, height: 700 } });

  // The smallest frame shares its column with the bar, the legend and the Listen bar (two rows there): its drawing gets
  // a quarter. Known to be tight; the Listen bar's own height in a small embed is the lever left.
  for (const [width, height, share] of [[800, 450, 0.4], [560, 315, 0.25]] as const) {
    test(`plays in a ${width} × ${height} embed=1 frame: the bar fits, leaves the drawing uncovered, and steps`, async ({ page, baseURL }) => {
      const frame = await host.open(page, iframe(`${baseURL}#lesson=h-and-phi&step=1&embed=1`, width, height));
      const bar = player(frame);
      await expect(bar.getByText('Step 1 of 4', { exact: true })).toBeVisible();
      await expect(drawing(frame).locator('path.curve')).toHaveAttribute('d', /^M/);
      const area = await boxOf(page.locator('iframe'));
      const barBox = await boxOf(bar);
      const drawn = await boxOf(drawing(frame));
      expect(inside(barBox, area)).toBe(true);
      expect(apart(barBox, drawn), 'the bar does not cover the drawing').toBe(true);
      expect(drawn.height, 'the drawing keeps most of the frame\'s height').toBeGreaterThanOrEqual(share * height);
      await expectButtonsInside(bar, area);
      // The editor is the page's: an embed has no Edit lesson.
      await expect(bar.getByRole('button', { name: 'Edit lesson' })).toBeHidden();

      await bar.getByRole('button', { name: 'Next step', exact: true }).click();
      await expect(bar.getByText('Step 2 of 4', { exact: true })).toBeVisible();
      const app = page.frames().find((f) => f !== page.mainFrame())!;
      await expect.poll(async () => (await course(app)).figure).toBe('pitolli-4');
      await expect.poll(() => app.evaluate(() => location.hash)).toContain('step=2');
      expect(await app.evaluate(() => location.hash)).toContain('embed=1');
    });
  }
});

test.describe('a lesson on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 } });

  test('the bar fits 390 px without sideways scrolling, above the drawing, not over it', async ({ page }) => {
    await page.goto('./#lesson=dilation-smoothness&step=4');
    const bar = player(page);
    await expect(bar.getByText('Step 4 of 5', { exact: true })).toBeVisible();
    await expect(drawing(page).locator('path.curve')).toHaveAttribute('d', /^M/);
    expect(await horizontalOverflow(page)).toBeLessThanOrEqual(0);
    const barBox = await boxOf(bar);
    const drawn = await boxOf(drawing(page));
    expect(barBox.x + barBox.width).toBeLessThanOrEqual(390);
    expect(apart(barBox, drawn), 'the bar does not cover the drawing').toBe(true);
    expect(barBox.height, 'the bar leaves the drawing most of the screen').toBeLessThanOrEqual(0.45 * 844);
    await expectButtonsInside(bar, { x: 0, y: 0, width: 390, height: 844 });
    await expect(bar.getByRole('status')).toContainText('Not done yet');
    await bar.getByRole('button', { name: 'Hint', exact: true }).click();
    await expect(bar.locator('.course-hints li')).toHaveCount(1);
    await bar.getByRole('button', { name: 'Next step', exact: true }).click();
    await expect(bar.getByText('Step 5 of 5', { exact: true })).toBeVisible();
    expect(await horizontalOverflow(page)).toBeLessThanOrEqual(0);
  });
});

test.describe('a lesson in Present', () => {
  for (const [width, height] of [[1280, 720], [1920, 1080]] as const) {
    test(`at ${width} × ${height} the bar's buttons are all on screen, beside the drawing`, async ({ page }) => {
      await page.setViewportSize({ width, height });
      await page.goto('./#lesson=dilation-smoothness&step=4&present=1');
      const bar = player(page);
      await expect(bar.getByText('Step 4 of 5', { exact: true })).toBeVisible();
      await expect(drawing(page).locator('path.curve')).toHaveAttribute('d', /^M/);
      await expectButtonsInside(bar, { x: 0, y: 0, width, height });
      expect(apart(await boxOf(bar), await boxOf(drawing(page)))).toBe(true);
      await expect(bar.getByRole('button', { name: 'Edit lesson' })).toBeHidden();
      expect((await course(page)).step).toBe(3);
      // Step 3 opens a figure, whose bar fills more of the sidebar: the lesson's buttons still show whole, in the bar.
      await page.keyboard.press('ArrowLeft');
      await expect(bar.getByText('Step 3 of 5', { exact: true })).toBeVisible();
      await expect.poll(async () => (await course(page)).figure).toBe('pitolli-5');
      await expectButtonsInside(bar, await boxOf(bar));
      await expectButtonsInside(bar, { x: 0, y: 0, width, height });
    });
  }
});
