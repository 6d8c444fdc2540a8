import type { Download, Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { DEFAULT_HASH, openApp } from './app';
import { imageDir } from './imageDir';
import { curvePoints, pitolliMask } from '../../src/core/index';
import { designMap, dxfLayer, lwpolylineVertices, readDxf, splinePoints, svgPathPoints, tikzCurve, twoSided, type XY } from '../shared/curveFiles';

const PI_C: XY[] = [[0, 0], [1, 0], [0.5, 0.6667], [1, 1], [0, 1]];

/** The link's curve, exactly: Pitolli h = 0.5, N = 2, M = 3 on its Π_c, 729 points per span. */
function exactCurve(): XY[] {
  const xy = curvePoints(Float64Array.from(PI_C.flat()), pitolliMask(0.5, 2, 3), 6, { closed: true });
  const out: XY[] = [];
  for (let i = 0; i < xy.length; i += 2) out.push([xy[i]!, xy[i + 1]!]);
  return [...out, out[0]!];
}

const dialog = (page: Page) => page.getByRole('dialog', { name: 'Export curve' });
const line = (page: Page) => dialog(page).locator('.curve-export-line');

async function openDialog(page: Page): Promise<void> {
  const more = page.getByRole('button', { name: 'More', exact: true });
  if (await more.isVisible()) await more.click();
  await page.getByRole('button', { name: 'Export curve…' }).click();
  await expect(dialog(page)).toBeVisible();
  await expect(line(page)).toHaveText(/^\d+ Bézier segments?, max error /, { timeout: 20_000 });
}

async function text(download: Download): Promise<string> {
  const chunks = await (await download.createReadStream()).toArray();
  return Buffer.concat(chunks).toString('utf8');
}

async function downloadAs(page: Page, format: string): Promise<{ name: string; body: string }> {
  await dialog(page).getByLabel('Format').selectOption({ label: format });
  await expect(dialog(page).getByRole('button', { name: 'Download' })).toBeEnabled({ timeout: 20_000 });
  const [download] = await Promise.all([page.waitForEvent('download'), dialog(page).getByRole('button', { name: 'Download' }).click()]);
  return { name: download.suggestedFilename(), body: await text(download) };
}

const unitLength = (map: (p: XY) => XY): number => {
  const [a, b] = [map([0, 0]), map([1, 0])];
  return Math.hypot(b[0] - a[0], b[1] - a[1]);
};

test('Export curve writes SVG, DXF and TikZ that read back as the exact curve within the tolerance', async ({ page }) => {
  test.setTimeout(90_000);
  await openApp(page, DEFAULT_HASH);
  await openDialog(page);
  await expect(dialog(page).getByLabel('Tolerance', { exact: true })).toHaveValue('0.1');
  await dialog(page).getByLabel('Include').selectOption('figure');
  await expect(line(page)).toHaveText(/^\d+ Bézier segments?, max error /, { timeout: 20_000 });
  const exact = exactCurve();
  const count = Number(/^(\d+)/.exec((await line(page).textContent()) ?? '')![1]);
  // At most 3 cubics per control point would be the goal; this fitter's count is checked in the unit tests.
  expect(count).toBeGreaterThan(0);

  const svg = await downloadAs(page, 'SVG path');
  expect(svg.name).toMatch(/\.svg$/);
  expect(svg.body.match(/<svg/g)).toHaveLength(1);
  expect(svg.body).not.toMatch(/transform=/);
  const d = /<path class="curve" d="([^"]+)"/.exec(svg.body)![1]!;
  const path = svgPathPoints(d);
  expect(path.cubics).toBe(count);
  const circles = [...svg.body.matchAll(/<circle cx="([-\d.]+)" cy="([-\d.]+)"/g)].map((m): XY => [Number(m[1]), Number(m[2])]);
  const svgMap = designMap(circles, PI_C, true);
  const svgTolerance = 0.1 * unitLength(svgMap);
  expect(twoSided(path.points.map(svgMap), exact, 2 * svgTolerance)).toBeLessThanOrEqual(svgTolerance * 1.05);

  const dxf = await downloadAs(page, 'DXF');
  expect(dxf.name).toMatch(/\.dxf$/);
  const file = readDxf(dxf.body);
  expect(file.header.has('$INSUNITS')).toBe(true);
  const polygon = lwpolylineVertices(file.entities.find((e) => e.type === 'LWPOLYLINE' && dxfLayer(e) === 'control-polygon')!);
  const dxfMap = designMap(polygon.vertices, PI_C, false);
  const dxfTolerance = 0.1 * unitLength(dxfMap);
  const spline = splinePoints(file.entities.find((e) => e.type === 'SPLINE')!);
  expect(twoSided(spline.points.map(dxfMap), exact, 2 * dxfTolerance)).toBeLessThanOrEqual(dxfTolerance * 1.05);
  const cut = lwpolylineVertices(file.entities.find((e) => e.type === 'LWPOLYLINE' && dxfLayer(e) === 'curve-polyline')!).vertices.map(dxfMap);
  expect(twoSided([...cut, cut[0]!], exact, 2 * dxfTolerance)).toBeLessThanOrEqual(dxfTolerance * 1.05);

  const tikz = await downloadAs(page, 'TikZ');
  expect(tikz.name).toMatch(/\.tex$/);
  const read = tikzCurve(tikz.body);
  expect(read.cubics).toBe(count);
  const tikzMap = designMap(read.polygon, PI_C, false);
  const tikzTolerance = ((0.1 * 2.54) / 96) * unitLength(tikzMap);
  expect(twoSided(read.points.map(tikzMap), exact, 2 * tikzTolerance)).toBeLessThanOrEqual(tikzTolerance * 1.05);
});

test('Copy puts the SVG path d or the TikZ code on the clipboard, and the live line follows the tolerance', async ({ page, context }) => {
  test.setTimeout(90_000);
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await openApp(page, DEFAULT_HASH);
  await openDialog(page);
  const fine = (await line(page).textContent()) ?? '';
  await dialog(page).getByRole('button', { name: 'Copy' }).click();
  await expect(dialog(page).locator('.curve-export-note')).toHaveText("The SVG path's d was copied.");
  const d = await page.evaluate(() => navigator.clipboard.readText());
  expect(d).toMatch(/^M[-\d.]+,[-\d.]+C/);
  expect(svgPathPoints(d).closed).toBe(true);

  const tolerance = dialog(page).getByLabel('Tolerance', { exact: true });
  await tolerance.fill('2');
  await expect(line(page)).not.toHaveText(fine, { timeout: 20_000 });
  await expect(line(page)).toHaveText(/^\d+ Bézier segments?, max error /, { timeout: 20_000 });
  const coarse = Number(/^(\d+)/.exec((await line(page).textContent()) ?? '')![1]);
  expect(coarse).toBeLessThan(Number(/^(\d+)/.exec(fine)![1]));
  const error = Number(/max error ([\d.e-]+) px/.exec((await line(page).textContent()) ?? '')![1]);
  expect(error).toBeLessThanOrEqual(2);

  await tolerance.fill('abc');
  await expect(tolerance).toHaveAttribute('aria-invalid', 'true');
  await expect(dialog(page).getByRole('button', { name: 'Download' })).toBeDisabled();
  await tolerance.fill('2');
  await expect(dialog(page).getByRole('button', { name: 'Download' })).toBeEnabled({ timeout: 20_000 });

  await dialog(page).getByLabel('Format').selectOption({ label: 'TikZ' });
  await dialog(page).getByRole('button', { name: 'Copy' }).click();
  await expect(dialog(page).locator('.curve-export-note')).toHaveText('The TikZ code was copied.');
  const code = await page.evaluate(() => navigator.clipboard.readText());
  expect(tikzCurve(code).cubics).toBe(coarse);
  await page.keyboard.press('Escape');
  await expect(dialog(page)).toBeHidden();
});

test('an exact B-spline says so, with no error to speak of', async ({ page }) => {
  await openApp(page, '#family=bspline&N=3&M=2&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1');
  await openDialog(page);
  await expect(line(page)).toHaveText('5 Bézier segments, max error 0 px');
  await expect(dialog(page).locator('.curve-export-kind')).toHaveText('exact: this curve is a B-spline');
});

for (const surface of [
  { name: 'page', viewport: { width: 1280, height: 800 }, hash: DEFAULT_HASH, touch: false },
  { name: 'phone', viewport: { width: 390, height: 844 }, hash: DEFAULT_HASH, touch: true },
  { name: 'present', viewport: { width: 1280, height: 720 }, hash: `${DEFAULT_HASH}&present=1`, touch: false },
  { name: 'tablet', viewport: { width: 820, height: 1180 }, hash: DEFAULT_HASH, touch: true },
]) {
  test.describe(`on ${surface.name}`, () => {
    test.use({ viewport: surface.viewport, hasTouch: surface.touch, isMobile: surface.touch });
    test(`the dialog fits the ${surface.name} screen`, async ({ page }) => {
      await openApp(page, surface.hash);
      if (surface.name === 'present') {
        // Presentation hides the toolbar; the dialog opened from it must still fit the screen.
        await page.locator('.toolbar button', { hasText: 'Export curve…' }).dispatchEvent('click');
        await expect(line(page)).toHaveText(/^\d+ Bézier segments?, max error /, { timeout: 20_000 });
      } else {
        await openDialog(page);
      }
      const box = (await dialog(page).boundingBox())!;
      expect(box.x).toBeGreaterThanOrEqual(0);
      expect(box.x + box.width).toBeLessThanOrEqual(surface.viewport.width);
      expect(box.y + box.height).toBeLessThanOrEqual(surface.viewport.height);
      for (const name of ['Download', 'Copy', 'Close']) await expect(dialog(page).getByRole('button', { name })).toBeInViewport();
      const scrolls = await dialog(page).evaluate((node) => node.scrollWidth > node.clientWidth + 1);
      expect(scrolls, 'the dialog scrolls sideways').toBe(false);
      await page.screenshot({ path: imageDir(`exportCurve-${surface.name}.png`) });
    });
  });
}
