import { test, expect } from './fixtures';
import { closedCurveMean, controlPoint, curve, maskTitles, openApp, slider } from './app';

test('the page loads the default scene with no console or page errors', async ({ page }) => {
  await openApp(page);

  await expect(page.getByRole('combobox', { name: 'Scheme' })).toHaveValue('pitolli');
  await expect(slider(page, 'h')).toHaveValue('0.5');
  await expect(slider(page, 'N')).toHaveValue('2');
  await expect(slider(page, 'M')).toHaveValue('3');
  await expect(page.getByRole('checkbox', { name: 'Closed' })).toBeChecked();
  await expect(curve(page)).toHaveAttribute('aria-label', 'Limit curve');
  for (let k = 1; k <= 5; k++) await expect(controlPoint(page, k)).toHaveCount(1);
  await expect(controlPoint(page, 6)).toHaveCount(0);
  await expect(page.locator('svg[aria-label="Refinable function"]')).toBeVisible();
});

test('the default mask is Pitolli (25) with h = 1/2, N = 2, M = 3: [1, 6, 12, 16, 12, 6, 1] / 18', async ({ page }) => {
  await openApp(page);
  // By hand: (1/2)·[1,3,6,7,6,3,1]/9 + (1/2)·[0,1,2,3,2,1,0]/3.
  const exact = [1, 6, 12, 16, 12, 6, 1].map((n) => n / 18);
  await expect.poll(async () => (await maskTitles(page)).length).toBe(exact.length);
  const values = (await maskTitles(page)).map((title, k) => {
    const [name, value] = title.split(' = ');
    expect(name).toBe(`a${k}`);
    return Number(value);
  });
  values.forEach((value, k) => expect(value).toBeCloseTo(exact[k]!, 14));
});

test('the default closed curve has the mean of Π_c, (1/2, 8/15), as the mean of its vertices', async ({ page }) => {
  await openApp(page);
  const [x, y] = await closedCurveMean(page);
  expect(x).toBeCloseTo(1 / 2, 5);
  expect(y).toBeCloseTo(8 / 15, 5);
});
