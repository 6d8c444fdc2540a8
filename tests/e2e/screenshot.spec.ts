import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { test, expect } from './fixtures';
import { maskTitles, openApp } from './app';

const SCREENSHOT = fileURLToPath(new URL('../../docs/screenshot.png', import.meta.url));

test('the default scene is captured to docs/screenshot.png at 1280×800 for the README', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await openApp(page);
  await expect(page.locator('svg[aria-label="Refinable function"] path').first()).toHaveAttribute('d', /^M/);
  await expect.poll(async () => (await maskTitles(page)).length).toBe(7);
  await page.evaluate(() => document.fonts.ready);

  await page.screenshot({ path: SCREENSHOT, animations: 'disabled' });

  // PNG: 8-byte signature, then the IHDR chunk with width and height as big-endian 32-bit integers.
  const png = readFileSync(SCREENSHOT);
  expect(png.subarray(1, 4).toString('latin1')).toBe('PNG');
  expect(png.readUInt32BE(16)).toBe(1280);
  expect(png.readUInt32BE(20)).toBe(800);
});
