import { test, expect } from './fixtures';
import { hashParams, openApp, setSlider } from './app';

test('the share link follows an edit without adding history entries', async ({ page }) => {
  await openApp(page);
  const historyLength = await page.evaluate(() => history.length);

  await setSlider(page, 'h', 0.25);
  await expect.poll(async () => (await hashParams(page)).get('h')).toBe('0.25');
  await setSlider(page, 'N', 3);
  await expect.poll(async () => (await hashParams(page)).get('N')).toBe('3');

  const params = await hashParams(page);
  expect(params.get('family')).toBe('pitolli');
  expect(params.get('M')).toBe('3');
  expect(params.get('closed')).toBe('1');
  // replaceState, not pushState: Back still leaves the app.
  expect(await page.evaluate(() => history.length)).toBe(historyLength);
});

test('reloading the updated share link restores the edit', async ({ page }) => {
  await openApp(page);
  await setSlider(page, 'h', 0.75);
  await expect.poll(async () => (await hashParams(page)).get('h')).toBe('0.75');
  const link = await page.evaluate(() => location.href);

  await page.goto('about:blank');
  await page.goto(link);
  await expect(page.getByRole('slider', { name: 'h', exact: true })).toHaveValue('0.75');
});
