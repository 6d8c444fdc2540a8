import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { openApp } from './app';

const chart = (page: Page) => page.getByRole('img', { name: 'Operator S f', exact: true });
const field = (page: Page) => page.getByRole('textbox', { name: 'f(x)', exact: true });

async function functionMode(page: Page): Promise<void> {
  await openApp(page, '#family=pitolli&h=0.5&N=2&M=3&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1');
  await page.getByRole('checkbox', { name: 'Function mode (S f)', exact: true }).check();
  await field(page).fill('x');
  await expect(chart(page).locator('path.sf-operator')).toHaveAttribute('d', /^M/);
}

/** The operator path's numbers: all finite, and not all on one horizontal line. */
async function drawnY(page: Page): Promise<number[]> {
  const d = (await chart(page).locator('path.sf-operator').getAttribute('d')) ?? '';
  const numbers = d.match(/-?\d+(?:\.\d+)?(?:e[-+]?\d+)?|NaN|Infinity/g) ?? [];
  return numbers.filter((_, i) => i % 2 === 1).map(Number);
}

test('1e-310·x draws S f on an axis in units of 10⁻³¹⁰, without an uncaught error', async ({ page }) => {
  await functionMode(page);
  await field(page).fill('1e-310*x');
  await expect(chart(page).locator('.sf-unit')).toHaveText('× 10⁻³¹⁰');
  const ys = await drawnY(page);
  expect(ys.every(Number.isFinite)).toBe(true);
  expect(Math.max(...ys) - Math.min(...ys)).toBeGreaterThan(100);
  await expect(chart(page).locator('.y-axis .tick')).not.toHaveCount(0);
});

test('1e308·sin(x) draws S f on an axis in units of 10³⁰⁷, not an empty chart', async ({ page }) => {
  await functionMode(page);
  await field(page).fill('1e308*sin(x)');
  await expect(chart(page).locator('.sf-unit')).toHaveText('× 10³⁰⁷');
  const ys = await drawnY(page);
  expect(ys.length).toBeGreaterThan(100);
  expect(ys.every(Number.isFinite)).toBe(true);
  expect(Math.max(...ys) - Math.min(...ys)).toBeGreaterThan(100);
});

test('values past the largest double say which sample is out of reach, and the next function draws again', async ({ page }) => {
  await functionMode(page);
  await field(page).fill('1e308*x*10');
  await expect(field(page)).toHaveAccessibleDescription(/^S f: f\(ξ_k\) must be finite at every ξ_k = k \+ L\/2; f\(-?[\d.]+\) = -Infinity \(k = -?\d+\)\.$/);
  await expect(chart(page).locator('path.sf-operator')).toHaveCount(0);
  await field(page).fill('x*x');
  await expect(chart(page).locator('path.sf-operator')).toHaveAttribute('d', /^M/);
  await expect(field(page)).toHaveAccessibleDescription('');
  await expect(chart(page).locator('.sf-unit')).toHaveText('');
});
