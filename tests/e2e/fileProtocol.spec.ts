import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
// The plain test, not ./fixtures: from file:// the browser itself logs the blocked module scripts as errors, which is
// the very situation under test.
import { test, expect } from '@playwright/test';

test('dist/index.html opened from file:// says to serve the folder over http, and how', async ({ page }) => {
  const index = pathToFileURL(resolve(process.env.RIPPLET_DIST ?? 'dist', 'index.html')).href;
  await page.goto(index);
  const notice = page.getByRole('heading', { name: 'Ripplet needs a web server' });
  await expect(notice).toBeVisible();
  await expect(page.getByText('file://', { exact: true })).toBeVisible();
  await expect(page.getByText('python3 -m http.server 8000')).toBeVisible();
  await expect(page.getByText('http://localhost:8000/')).toBeVisible();
});

test('over http the notice never shows: the app replaces it', async ({ page }) => {
  await page.goto('./');
  await expect(page.locator('svg[aria-label="Curve editor"] path.curve')).toHaveAttribute('d', /^M/);
  await expect(page.getByRole('heading', { name: 'Ripplet needs a web server' })).toHaveCount(0);
});
