import { test, expect } from './fixtures';
import { curveData, hashParams, openApp, pathPoints } from './app';

// Default scene: Pitolli N = 2, M = 3 has support L = N + 1 = 3, and Π_c has n = 5 points.
const LEVEL = 2;
const CLOSED_VERTICES = 5 * 3 ** LEVEL; // n·M^J: every γ(i / M^J) of one period
const OPEN_VERTICES = (5 - 3 + 1) * 3 ** LEVEL + 1; // n − L + 1 spans, both ends included

test('toggling Closed switches between the closed and the open limit curve', async ({ page }) => {
  await openApp(page);
  await page.getByRole('combobox', { name: 'Level' }).selectOption(String(LEVEL));
  const closed = page.getByRole('checkbox', { name: 'Closed' });

  await expect.poll(async () => pathPoints(await curveData(page)).length).toBe(CLOSED_VERTICES);
  expect(await curveData(page)).toMatch(/Z$/);

  await closed.uncheck();
  await expect.poll(async () => pathPoints(await curveData(page)).length).toBe(OPEN_VERTICES);
  expect(await curveData(page)).not.toMatch(/Z/);
  await expect.poll(async () => (await hashParams(page)).get('closed')).toBe('0');

  await closed.check();
  await expect.poll(async () => pathPoints(await curveData(page)).length).toBe(CLOSED_VERTICES);
  expect(await curveData(page)).toMatch(/Z$/);
  await expect.poll(async () => (await hashParams(page)).get('closed')).toBe('1');
});

test('an open curve with interpolating ends starts at the first control point and ends at the last', async ({ page }) => {
  await openApp(page);
  await page.getByRole('checkbox', { name: 'Closed' }).uncheck();
  await page.getByRole('combobox', { name: 'Ends' }).selectOption('interpolate');
  await expect.poll(async () => (await hashParams(page)).get('ends')).toBe('interpolate');

  await expect.poll(async () => {
    const points = pathPoints(await curveData(page));
    const first = points[0]!;
    const last = points[points.length - 1]!;
    // Π_c runs from (0, 0) to (0, 1).
    return Math.max(Math.abs(first[0]), Math.abs(first[1]), Math.abs(last[0]), Math.abs(last[1] - 1));
  }).toBeLessThan(1e-6);
});
