import { test, expect } from './fixtures';
import { DEFAULT_HASH, openApp } from './app';
import { openEveryCard, scrollBoxes, smallTargets, smallText } from './targetChecks';

// WCAG 2.2's 2.5.8: every target is at least 24 × 24 px, or spaced as it allows; and no text is under 12 px.
const SCREENS = [
  { name: 'a small phone', viewport: { width: 320, height: 640 }, touch: true },
  { name: 'a phone', viewport: { width: 390, height: 844 }, touch: true },
  { name: 'a tablet', viewport: { width: 820, height: 1180 }, touch: true },
  { name: 'a laptop', viewport: { width: 1280, height: 800 }, touch: false },
] as const;

const mask = (page: import('@playwright/test').Page) => page.locator('svg[aria-label="Mask coefficients"] rect').first();

for (const screen of SCREENS) {
  test.describe(`on ${screen.name}, ${screen.viewport.width} × ${screen.viewport.height}`, () => {
    test.use({ viewport: screen.viewport, isMobile: screen.touch, hasTouch: screen.touch });

    // One context for the four views, each opened afresh: a new link on an open page would be an edit of its link.
    test('every target is 24 × 24 px or spaced as 2.5.8 allows, and no text is under 12 px: with every card open, side by side, present=1 and embed=1', async ({ page }) => {
      test.setTimeout(60_000);
      await test.step('with every card open', async () => {
        await openApp(page);
        await expect(mask(page)).toBeAttached();
        await openEveryCard(page);
        await expect(page.locator('.points-table')).toBeVisible();
        expect(await smallTargets(page)).toEqual([]);
        expect(await smallText(page)).toEqual([]);
      });

      await test.step('side by side, with every card open', async () => {
        await page.goto('about:blank');
        await openApp(page, `${DEFAULT_HASH}&compare=family:bspline,N:2,M:3`);
        await expect(page.getByRole('slider', { name: 'N (right)' })).toBeVisible();
        await openEveryCard(page);
        expect(await smallTargets(page)).toEqual([]);
        expect(await smallText(page)).toEqual([]);
      });

      for (const mode of ['present=1', 'embed=1']) {
        await test.step(mode, async () => {
          await page.goto('about:blank');
          await openApp(page, `${DEFAULT_HASH}&${mode}`);
          await expect(page.getByRole('slider', { name: 'h', exact: true })).toBeVisible();
          expect(await smallTargets(page)).toEqual([]);
          expect(await smallText(page)).toEqual([]);
        });
      }
    });
  });
}

test.describe('the sliders and checkboxes themselves', () => {
  test.use({ viewport: { width: 390, height: 844 }, isMobile: true, hasTouch: true });

  test('a range input is 24 px tall with a thumb of 24 px, and a checkbox is 24 × 24 px', async ({ page }) => {
    await openApp(page);
    const h = page.getByRole('slider', { name: 'h', exact: true });
    expect((await h.boundingBox())!.height).toBeGreaterThanOrEqual(24);
    const thumb = await h.evaluate((input) => {
      const style = getComputedStyle(input, '::-webkit-slider-thumb');
      return [parseFloat(style.width), parseFloat(style.height)];
    });
    expect(Math.min(...thumb)).toBeGreaterThanOrEqual(24);
    for (const box of await page.locator('input[type="checkbox"]:visible').all()) {
      const { width, height } = (await box.boundingBox())!;
      expect(Math.min(width, height)).toBeGreaterThanOrEqual(24);
    }
  });
});

test.describe('on a laptop, 1280 × 800', () => {
  test('a column that scrolls on its own fades at the edge with more beyond it, and no smaller box scrolls', async ({ page }) => {
    await openApp(page);
    await expect(page.locator('.properties dl')).toBeAttached();
    const side = page.getByRole('complementary', { name: 'Details' });
    const fade = (edge: '::before' | '::after') => side.evaluate((box, pseudo) => {
      const style = getComputedStyle(box, pseudo);
      return { opacity: Number(style.opacity), gradient: style.backgroundImage.includes('gradient') };
    }, edge);
    await expect(side).toHaveAttribute('data-scroll-below', '');
    await expect.poll(() => fade('::after')).toEqual({ opacity: 1, gradient: true });
    expect((await fade('::before')).opacity, 'nothing above yet').toBe(0);
    await side.evaluate((box) => box.scrollTo(0, box.scrollHeight));
    await expect(side).toHaveAttribute('data-scroll-above', '');
    await expect(side).not.toHaveAttribute('data-scroll-below');
    await expect.poll(async () => (await fade('::after')).opacity).toBe(0);
    await expect.poll(async () => (await fade('::before')).opacity).toBe(1);
    // Every box that scrolls on its own is most of the screen: 60 % of its height at least.
    const boxes = await scrollBoxes(page);
    expect(boxes.length, 'the Details column scrolls').toBeGreaterThan(0);
    expect(boxes.filter((box) => box.height < 0.6 * 800)).toEqual([]);
  });
});
