import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { closedCurveMean, controlPoint, hashParams, linkPoints, openApp } from './app';

/** Waits until the share link holds a point 2, other than `previous`, and returns it. */
async function nextPoint2(page: Page, previous: readonly number[]): Promise<readonly number[]> {
  // A link not yet written holds no point: that is not a new one.
  await expect.poll(async () => linkPoints(await hashParams(page))[1] ?? previous).not.toEqual(previous);
  return linkPoints(await hashParams(page))[1]!;
}

test('arrow keys move the focused control point by 0.01, and by 0.1 with Shift', async ({ page }) => {
  await openApp(page);
  const start = await closedCurveMean(page);
  const handle = controlPoint(page, 2);
  await handle.focus();
  await expect(handle).toBeFocused();

  await page.keyboard.press('ArrowRight');
  const right = await nextPoint2(page, [1, 0]);
  expect(right[0]).toBeCloseTo(1.01, 9);
  expect(right[1]).toBeCloseTo(0, 9);
  // The curve moves with the point: its vertex mean (that of the control points) by 0.01 / 5.
  await expect.poll(async () => (await closedCurveMean(page))[0] - start[0]).toBeCloseTo(0.002, 5);

  await page.keyboard.press('Shift+ArrowUp');
  const up = await nextPoint2(page, right);
  expect(up[0]).toBeCloseTo(1.01, 9);
  expect(up[1]).toBeCloseTo(0.1, 9);
  await expect.poll(async () => (await closedCurveMean(page))[1] - start[1]).toBeCloseTo(0.02, 5);

  await expect(handle).toBeFocused();
  await page.keyboard.press('ArrowLeft');
  const back = await nextPoint2(page, up);
  expect(back[0]).toBeCloseTo(1, 9);
  expect(back[1]).toBeCloseTo(0.1, 9);
});
