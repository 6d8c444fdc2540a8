import type { Page } from '@playwright/test';
import { curve, openApp } from './app';
import { expect, test } from './fixtures';

// At h = −0.5 φ takes negative values, so the closed curve swings outside its polygon's box.
const OVERSHOOT = '#family=pitolli&h=-0.5&N=2&M=3&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1';

/** How far the drawn curve reaches past the editor's edges, in pixels (0 when it lies inside). */
async function overflow(page: Page): Promise<number> {
  const svg = (await page.locator('svg[aria-label="Curve editor"]').boundingBox())!;
  const drawn = (await curve(page).boundingBox())!;
  return Math.max(0, svg.x - drawn.x, svg.y - drawn.y, drawn.x + drawn.width - (svg.x + svg.width), drawn.y + drawn.height - (svg.y + svg.height));
}

for (const width of [390, 1280]) {
  test(`a link at h = −0.5 opens with the whole overshooting curve in view, without Fit view, at ${width} px`, async ({ page }) => {
    await page.setViewportSize({ width, height: 800 });
    await openApp(page, OVERSHOOT);
    await expect.poll(() => overflow(page)).toBe(0);
  });
}

test('after the user zooms in, a new frame keeps their view instead of fitting again', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await openApp(page, OVERSHOOT);
  await expect.poll(() => overflow(page)).toBe(0);
  const editor = page.locator('svg[aria-label="Curve editor"]');
  const box = (await editor.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  for (let i = 0; i < 6; i++) await page.mouse.wheel(0, -200);
  await expect.poll(() => overflow(page)).toBeGreaterThan(0);
  const zoomed = await overflow(page);
  const before = await curve(page).getAttribute('d');
  await page.getByRole('slider', { name: 'h', exact: true }).focus();
  await page.keyboard.press('ArrowRight');
  await expect(curve(page)).not.toHaveAttribute('d', before!);
  expect(await overflow(page)).toBeGreaterThan(zoomed / 2);
});
