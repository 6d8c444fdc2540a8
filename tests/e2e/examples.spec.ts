import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { startHostSite, type HostFiles, type HostSite } from './hostPage';
import { imageDir } from './imageDir';

/*
 * examples/host.html and examples/element.html as a course site of another origin serves them, pointed at the built
 * app on its sub-path with ?app=: they work as they are, and the screenshots of both forms are taken here.
 */

const TYPES: Record<string, string> = { html: 'text/html; charset=utf-8', js: 'text/javascript', css: 'text/css' };
const files: HostFiles = Object.fromEntries(['host.html', 'host.js', 'host.css', 'element.html', 'element-page.js'].map((name) => [
  `/${name}`, { type: TYPES[name.split('.').pop()!]!, text: readFileSync(join('examples', name), 'utf8') },
]));

let host: HostSite;
test.beforeAll(async ({ baseURL }) => {
  host = await startHostSite(baseURL!, files);
});
test.afterAll(() => host.close());

const openExample = (page: Page, name: string, baseURL: string) => page.goto(`${host.origin}/${name}?app=${encodeURIComponent(baseURL)}`);

test('examples/host.html drives its frame: it reads the design, sets h, and shows a refusal', async ({ page, baseURL }) => {
  await page.setViewportSize({ width: 860, height: 900 });
  await openExample(page, 'host.html', baseURL!);
  const log = page.getByRole('list', { name: 'Messages' });
  await expect(log).toContainText('ripplet:state (first)');
  await expect(page.locator('#h')).toHaveText('0.5');
  const frame = page.frameLocator('#ripplet');
  await page.getByRole('button', { name: 'h = 0.25' }).click();
  await expect(frame.getByRole('slider', { name: 'h', exact: true })).toHaveValue('0.25');
  await expect(page.locator('#h')).toHaveText('0.25');
  await page.getByRole('button', { name: 'h = 9 (refused)' }).click();
  await expect(log).toContainText(/ripplet:error \(bad\): [^]*h must be/);
  await expect(frame.getByRole('slider', { name: 'h', exact: true })).toHaveValue('0.25');
  await page.getByRole('button', { name: 'B-spline on a square' }).click();
  await expect(frame.locator('svg[aria-label="Curve editor"] .handle')).toHaveCount(4);
  await expect(page.locator('#h')).toHaveText('(none)');
});

test('examples/element.html: two editors, and the button sets h on the first', async ({ page, baseURL }) => {
  await openExample(page, 'element.html', baseURL!);
  for (const id of ['ripplet', 'bspline']) await expect(page.locator(`#${id} svg[aria-label="Curve editor"] path.curve`)).toHaveAttribute('d', /^M/);
  await expect(page.locator('#points')).toHaveText('(0, 0) (2, 0) (2, 2) (0, 2)');
  await page.getByRole('button', { name: 'h = 0.25' }).click();
  await expect(page.locator('#h')).toHaveText('0.25');
  await expect(page.locator('#ripplet').getByRole('slider', { name: 'h', exact: true })).toHaveValue('0.25');
  await expect(page.locator('#bspline').getByRole('slider', { name: 'h', exact: true })).toHaveCount(0);
});

test.describe('screenshots', () => {
  for (const [width, height] of [[800, 450], [560, 315]] as const) {
    test(`the embed in a ${width} × ${height} frame`, async ({ page, baseURL }) => {
      await page.setViewportSize({ width: width + 40, height: height + 40 });
      await host.open(page, `<iframe src="${baseURL}#family=pitolli&h=0.5&N=2&M=3&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1&embed=1" width="${width}" height="${height}" title="Ripplet" style="border:0"></iframe>`);
      const frame = page.frameLocator('iframe');
      await expect(frame.locator('svg[aria-label="Curve editor"] path.curve')).toHaveAttribute('d', /^M/);
      await page.locator('iframe').screenshot({ path: imageDir(`embed/embed-${width}x${height}.png`) });
    });
  }
  for (const [name, width, height] of [['desktop', 1280, 1000], ['phone', 390, 844]] as const) {
    test(`examples/element.html on a ${name}`, async ({ page, baseURL }) => {
      await page.setViewportSize({ width, height });
      await openExample(page, 'element.html', baseURL!);
      for (const id of ['ripplet', 'bspline']) await expect(page.locator(`#${id} svg[aria-label="Curve editor"] path.curve`)).toHaveAttribute('d', /^M/);
      await page.screenshot({ path: imageDir(`embed/element-${name}.png`), fullPage: true });
    });
  }
});
