import { mkdirSync, readFileSync } from 'node:fs';
import { dirname } from 'node:path';
import { test, expect } from './fixtures';
import { maskTitles, openApp } from './app';
import { imageDir } from './imageDir';

const SCREENSHOT = imageDir('screenshot.png');

test('the default scene is captured as the README screenshot, screenshot.png at 1280×800 for the README', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await openApp(page);
  await expect(page.locator('svg[aria-label="Refinable function"] path').first()).toHaveAttribute('d', /^M/);
  await expect.poll(async () => (await maskTitles(page)).length).toBe(7);
  await page.evaluate(() => document.fonts.ready);

  mkdirSync(dirname(SCREENSHOT), { recursive: true });
  await page.screenshot({ path: SCREENSHOT, animations: 'disabled' });

  // PNG: 8-byte signature, then the IHDR chunk with width and height as big-endian 32-bit integers.
  const png = readFileSync(SCREENSHOT);
  expect(png.subarray(1, 4).toString('latin1')).toBe('PNG');
  expect(png.readUInt32BE(16)).toBe(1280);
  expect(png.readUInt32BE(20)).toBe(800);
});
