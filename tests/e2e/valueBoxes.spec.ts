import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { openApp, settled } from './app';

// The longest values the sliders' steps give: a box that cuts a digit off shows a wrong number.
const LONGEST: Readonly<Record<string, string>> = { h: '-0.125', N: '12', M: '3' };

/** For each shown value box: its parameter and whether the text it holds fits in it. */
const boxesFit = (page: Page) =>
  page.locator('input.param-number').evaluateAll((inputs, longest) =>
    inputs
      .filter((input) => (input as HTMLElement).offsetParent !== null)
      .map((element) => {
        const input = element as HTMLInputElement;
        const name = input.closest<HTMLElement>('.param')?.dataset['param'] ?? '';
        input.value = longest[name] ?? input.value;
        return { name, fits: input.scrollWidth <= input.clientWidth };
      }),
  LONGEST);

const SURFACES = [
  ['the page', '', 1280, 800],
  ['Present 1280 × 720', '#present=1', 1280, 720],
  ['Present 1920 × 1080 side by side', '#present=1&fig=pitolli-6', 1920, 1080],
  ['Present 1280 × 720 side by side', '#present=1&fig=pitolli-6', 1280, 720],
  ['Embed 800 × 450 side by side', '#embed=1&fig=pitolli-6', 800, 450],
  ['Embed 560 × 315', '#embed=1', 560, 315],
  ['a phone', '', 390, 844],
] as const;

test('on every surface each value box shows the whole of its longest value', async ({ page }) => {
  // Seven page loads in one test.
  test.setTimeout(90_000);
  for (const [surface, hash, width, height] of SURFACES) {
    await test.step(surface, async () => {
      await page.setViewportSize({ width, height });
      // A fresh load each time: from the app's own address, a new hash alone would not reload the page.
      await page.goto('about:blank');
      await openApp(page, hash);
      await settled(page);
      const boxes = await boxesFit(page);
      expect(boxes.length, surface).toBeGreaterThanOrEqual(3);
      expect(boxes.filter((box) => !box.fits), surface).toEqual([]);
    });
  }
});
