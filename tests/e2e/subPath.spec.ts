import { test, expect } from './fixtures';
import { openApp } from './app';

test('the app loads every asset from its sub-path with no failed request', async ({ page, baseURL }) => {
  const failures: string[] = [];
  const loaded: string[] = [];
  page.on('response', (response) => {
    if (response.status() >= 400) failures.push(`${response.status()} ${response.url()}`);
    else loaded.push(response.url());
  });
  page.on('requestfailed', (request) => failures.push(`${request.failure()?.errorText ?? 'failed'} ${request.url()}`));

  await openApp(page);
  await page.waitForLoadState('networkidle');

  expect(failures).toEqual([]);
  const outside = loaded.filter((url) => !url.startsWith(baseURL!) && !url.startsWith('data:') && !url.startsWith('blob:'));
  expect(outside, 'every request stays under the sub-path').toEqual([]);
  expect(loaded.some((url) => url.endsWith('.js')), 'a script loaded').toBe(true);
  expect(loaded.some((url) => url.endsWith('.css')), 'a stylesheet loaded').toBe(true);
});

test('the sub-path without its trailing slash redirects to the app', async ({ page, baseURL }) => {
  const response = await page.goto(baseURL!.replace(/\/$/, ''));
  expect(response?.ok()).toBe(true);
  expect(page.url()).toBe(baseURL);
  await expect(page.locator('svg[aria-label="Curve editor"] path.curve')).toHaveAttribute('d', /^M/);
});
