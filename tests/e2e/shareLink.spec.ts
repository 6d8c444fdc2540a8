import { test, expect } from './fixtures';
import { closedCurveMean, controlPoint, curveData, expectMask, maskTitles, openApp, pathPoints, slider } from './app';
import { gppMask } from '../../src/core/index';

test('a share link restores the GPP scheme, its sliders, its mask [1, 8, 14, 8, 1] / 16 and its points', async ({ page }) => {
  await openApp(page, '#family=gpp&m=3&h=4&closed=1&pts=0,0;2,0;2,1;0,1');

  await expect(page.getByRole('combobox', { name: 'Scheme' })).toHaveValue('gpp');
  await expect(slider(page, 'm')).toHaveValue('3');
  await expect(slider(page, 'h')).toHaveValue('4');
  await expect(slider(page, 'l')).toBeHidden();
  await expect(page.getByRole('checkbox', { name: 'Closed' })).toBeChecked();

  // docs/math.md: m = 3, h = 4 gives [1, 8, 14, 8, 1] / 16; these sixteenths are exact doubles.
  const exact = [1, 8, 14, 8, 1].map((n, k) => `a${k} = ${String(n / 16)}`);
  await expect.poll(() => maskTitles(page)).toEqual(exact);
  await expectMask(page, gppMask(3, 4));

  await expect(controlPoint(page, 4)).toHaveCount(1);
  await expect(controlPoint(page, 5)).toHaveCount(0);
  const [x, y] = await closedCurveMean(page);
  expect(x).toBeCloseTo(1, 5);
  expect(y).toBeCloseTo(0.5, 5);
});

test('a share link restores an open curve and its level', async ({ page }) => {
  await openApp(page, '#family=bspline&N=2&M=2&closed=0&level=3&pts=0,0;1,0;2,1;3,1');

  await expect(page.getByRole('combobox', { name: 'Scheme' })).toHaveValue('bspline');
  await expect(page.getByRole('checkbox', { name: 'Closed' })).not.toBeChecked();
  await expect(page.getByRole('combobox', { name: 'Level' })).toHaveValue('3');
  // Chaikin, docs/math.md: [1, 3, 3, 1] / 4.
  await expect.poll(() => maskTitles(page)).toEqual([1, 3, 3, 1].map((n, k) => `a${k} = ${String(n / 4)}`));

  // Support L = 3, so 4 points give n − L + 1 = 2 spans, 2·2³ + 1 vertices at level 3. With
  // φ(1) = φ(2) = 1/2 the curve runs from (P0 + P1)/2 to (P2 + P3)/2.
  await expect.poll(async () => pathPoints(await curveData(page)).length).toBe(17);
  const points = pathPoints(await curveData(page));
  expect(points[0]![0]).toBeCloseTo(0.5, 6);
  expect(points[0]![1]).toBeCloseTo(0, 6);
  expect(points[16]![0]).toBeCloseTo(2.5, 6);
  expect(points[16]![1]).toBeCloseTo(1, 6);
});
