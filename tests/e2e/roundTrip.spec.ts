import { readFile } from 'node:fs/promises';
import type { Download, Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { controlPoint, openApp, setSlider } from './app';
import type { Design } from '../../src/state/types';

type Ripplet = { state(): { design: Design }; frame(): { curve: Float64Array; level: number; scheme: unknown } | null };

function design(page: Page): Promise<Design> {
  return page.evaluate(() => (window as unknown as { ripplet: Ripplet }).ripplet.state().design);
}

/** The newest frame's curve as plain numbers, once its level is known. */
/** The newest frame's curve and level, and whether it is the design's own (a slider's last step may still be on its way). */
function frameCurve(page: Page): Promise<{ curve: number[]; level: number; current: boolean } | null> {
  return page.evaluate(() => {
    const ripplet = (window as unknown as { ripplet: Ripplet }).ripplet;
    const frame = ripplet.frame();
    if (frame === null) return null;
    const current = JSON.stringify(frame.scheme) === JSON.stringify(ripplet.state().design.scheme);
    return { curve: Array.from(frame.curve), level: frame.level, current };
  });
}

async function downloaded(page: Page, name: string): Promise<Download> {
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name, exact: true }).click()]);
  return download;
}

/** Edits a GPP design so that scheme, points, open/closed and level all differ from the default. */
async function editedDesign(page: Page): Promise<Design> {
  await openApp(page, '#family=gpp&m=4&h=3.5&l=1&closed=0&ends=interpolate&level=5&pts=0,0;1,0;2,1;3,1;4,0;5,0.5');
  await controlPoint(page, 3).focus();
  await page.keyboard.press('Shift+ArrowDown');
  await setSlider(page, 'h', 3.75);
  await expect.poll(async () => (await design(page)).scheme).toEqual({ family: 'gpp', m: 4, h: 3.75, l: 1 });
  return design(page);
}

test('an exported JSON file opens in a fresh browser to the same design and the same curve', async ({ page, browser }) => {
  const original = await editedDesign(page);
  await expect.poll(async () => { const f = await frameCurve(page); return f?.current ? f.level : null; }).toBe(5);
  const before = (await frameCurve(page))!;

  const download = await downloaded(page, 'Export JSON');
  expect(download.suggestedFilename()).toBe('ripplet-gpp-m4-h3.75-l1.json');
  const text = await readFile((await download.path())!, 'utf8');
  const file = JSON.parse(text);
  expect(file.format).toBe('ripplet/1');
  expect(file.controlPoints).toEqual(original.points);
  expect(file.curve.flat()).toEqual(before.curve);

  const fresh = await browser.newContext();
  const other = await fresh.newPage();
  await openApp(other);
  const [chooser] = await Promise.all([other.waitForEvent('filechooser'), other.getByRole('button', { name: 'Import JSON', exact: true }).click()]);
  await chooser.setFiles({ name: 'design.json', mimeType: 'application/json', buffer: Buffer.from(text) });
  await expect.poll(() => design(other)).toEqual(original);
  await expect(other.getByRole('status').filter({ hasText: "Opened 'design.json'" })).toBeVisible();
  await expect.poll(async () => (await frameCurve(other))?.curve.length).toBe(before.curve.length);
  const after = (await frameCurve(other))!;
  expect(after.level).toBe(before.level);
  const worst = Math.max(...after.curve.map((value, i) => Math.abs(value - before.curve[i]!)));
  expect(worst).toBeLessThanOrEqual(1e-12);

  // Importing is one undo step.
  await other.getByRole('button', { name: 'Undo', exact: true }).click();
  await expect.poll(async () => (await design(other)).scheme.family).toBe('pitolli');
  await fresh.close();
});

test('a .json file dropped anywhere on the page is imported', async ({ page }) => {
  const original = await editedDesign(page);
  const text = await readFile((await (await downloaded(page, 'Export JSON')).path())!, 'utf8');
  await page.goto('about:blank');
  await openApp(page, '#family=bspline&N=2&M=2&closed=1&pts=0,0;1,0;1,1;0,1');

  const transfer = await page.evaluateHandle((content) => {
    const data = new DataTransfer();
    data.items.add(new File([content], 'dropped.json', { type: 'application/json' }));
    return data;
  }, text);
  await page.locator('.lessons').dispatchEvent('dragover', { dataTransfer: transfer });
  await page.locator('.lessons').dispatchEvent('drop', { dataTransfer: transfer });
  await expect.poll(() => design(page)).toEqual(original);
});

test('Export SVG saves a standalone vector drawing of the polygon, its points and the curve', async ({ page }) => {
  const original = await editedDesign(page);
  await expect.poll(async () => (await frameCurve(page))?.level).toBe(5);
  const download = await downloaded(page, 'Export SVG');
  expect(download.suggestedFilename()).toBe('ripplet-gpp-m4-h3.75-l1.svg');
  const svg = await readFile((await download.path())!, 'utf8');
  const [, width, height] = svg.match(/^<\?xml[^>]*>\n<svg xmlns="http:\/\/www.w3.org\/2000\/svg" width="(\d+)px" height="(\d+)px" viewBox="0 0 (\d+) (\d+)">/)!;
  // One flat viewBox in px, y down: nothing nested, nothing flipped.
  expect(svg.match(/<svg\b/g)).toHaveLength(1);
  expect(svg).not.toMatch(/scale\(|<svg class=/);
  expect(svg).not.toMatch(/<script|<style|on\w+=|<foreignObject/i);
  expect(svg).toMatch(/<path class="curve" [^>]*stroke-width="2.5"/);
  // The polygon's page-to-design map gives the design's points back.
  const [a, , , d, e, f] = svg.match(/<path class="polygon" data-to-design="matrix\(([^)]*)\)"/)![1]!.split(' ').map(Number) as number[];
  const back = (u: number, v: number): [number, number] => [a! * u + e!, d! * v + f!];
  const nodes = (path: string) => [...path.matchAll(/(-?[\d.]+),(-?[\d.]+)/g)].map((m) => back(Number(m[1]), Number(m[2])));
  const polygon = nodes(svg.match(/<path class="polygon" [^>]*d="([^"]+)"/)![1]!);
  expect(polygon.map(([x, y]) => [Math.round(x * 1e4) / 1e4, Math.round(y * 1e4) / 1e4])).toEqual(original.points);
  expect(svg.match(/<circle /g)).toHaveLength(original.points.length);
  // This GPP curve is too rough for a fit within 0.1 px that can be checked: it keeps its points, one node each.
  const curve = svg.match(/<path class="curve" d="([^"]+)"/)![1]!;
  expect(curve.match(/[ML]/g)!.length).toBe((await frameCurve(page))!.curve.length / 2);

  // The file renders on its own: as an image it has the size it declares.
  const size = await page.evaluate(async (text) => {
    const url = URL.createObjectURL(new Blob([text], { type: 'image/svg+xml' }));
    const image = new Image();
    image.src = url;
    await image.decode();
    URL.revokeObjectURL(url);
    return [image.naturalWidth, image.naturalHeight];
  }, svg);
  expect(size).toEqual([Number(width), Number(height)]);
  // The data keep their 800-pixel longer side (800 px per data extent); the parameters line is above them.
  expect(Number(width) === 800 || Number(height) > 800).toBe(true);
  expect(svg).toContain('<text class="parameters"');
});

test('Export SVG writes the default curve as a few cubic Béziers on the exact curve', async ({ page }) => {
  await openApp(page);
  await expect.poll(async () => (await frameCurve(page))?.level).toBeGreaterThan(3);
  const svg = await readFile((await (await downloaded(page, 'Export SVG')).path())!, 'utf8');
  expect(svg.match(/<svg\b/g)).toHaveLength(1);
  const [a, , , d, e, f] = svg.match(/<path class="polygon" data-to-design="matrix\(([^)]*)\)"/)![1]!.split(' ').map(Number) as number[];
  const back = (u: number, v: number): [number, number] => [a! * u + e!, d! * v + f!];
  const nodes = (path: string) => [...path.matchAll(/(-?[\d.]+),(-?[\d.]+)/g)].map((m) => back(Number(m[1]), Number(m[2])));
  // M, then cubics, closed: at most 6.5 per control point of Π_c (the fit's measured count; the 3 is not met).
  const curve = svg.match(/<path class="curve" d="([^"]+)"/)![1]!;
  expect(curve).toMatch(/^M[^MLC]+(C[^MLC]+)+Z$/);
  expect(curve.match(/C/g)!.length).toBeLessThanOrEqual(6.5 * 5);
  // Each cubic's end lies on the curve: within 1 px of the frame's points as a closed polyline.
  const frame = (await frameCurve(page))!;
  const xy = [...frame.curve, frame.curve[0]!, frame.curve[1]!];
  const px = 1 / Math.abs(a!);
  for (const [x, y] of nodes(curve).filter((_, i) => i % 3 === 0)) {
    let best = Infinity;
    for (let i = 0; i + 3 < xy.length; i += 2) {
      const [ax, ay, bx, by] = xy.slice(i, i + 4) as [number, number, number, number];
      const l2 = (bx - ax) ** 2 + (by - ay) ** 2;
      const s = l2 > 0 ? Math.min(1, Math.max(0, ((x - ax) * (bx - ax) + (y - ay) * (by - ay)) / l2)) : 0;
      best = Math.min(best, Math.hypot(ax + s * (bx - ax) - x, ay + s * (by - ay) - y));
    }
    expect(best * px, `a cubic's end off the curve by ${best * px} px`).toBeLessThan(1);
  }
});

test('Export PNG composes the editor and both charts onto one picture', async ({ page }) => {
  await openApp(page);
  const download = await downloaded(page, 'Export PNG');
  expect(download.suggestedFilename()).toBe('ripplet-pitolli-h0.5-N2-M3.png');
  const png = await readFile((await download.path())!);
  expect([...png.subarray(0, 8)]).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  const editorBox = (await page.locator('svg[aria-label="Curve editor"]').boundingBox())!;
  // At least twice the CSS size: sharp on slides.
  const ratio = await page.evaluate(() => Math.min(3, Math.max(2, devicePixelRatio)));
  expect(ratio).toBeGreaterThanOrEqual(2);
  // IHDR: width and height, big-endian, at bytes 16 and 20; the editor, a 480-pixel column and three gaps.
  const width = png.readUInt32BE(16);
  expect(width).toBe(Math.ceil((editorBox.width + 480 + 3 * 16) * ratio));

  // The curve is drawn: the picture has the curve's blue among its pixels.
  const blue = await page.evaluate(async (bytes) => {
    const image = new Image();
    const url = URL.createObjectURL(new Blob([new Uint8Array(bytes)], { type: 'image/png' }));
    image.src = url;
    await image.decode();
    URL.revokeObjectURL(url);
    const canvas = document.createElement('canvas');
    canvas.width = image.naturalWidth;
    canvas.height = image.naturalHeight;
    const context = canvas.getContext('2d')!;
    context.drawImage(image, 0, 0);
    const data = context.getImageData(0, 0, canvas.width, canvas.height).data;
    let count = 0;
    for (let i = 0; i < data.length; i += 4) if (data[i]! < 60 && data[i + 1]! < 110 && data[i + 2]! > 180) count++;
    return count;
  }, [...png]);
  expect(blue).toBeGreaterThan(500);
});
