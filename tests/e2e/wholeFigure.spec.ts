import type { Download, Page } from '@playwright/test';
import { readFile } from 'node:fs/promises';
import { test, expect } from './fixtures';
import { openApp, settled } from './app';

/** One file for one figure (Export SVG, Export PNG, print) and small embeds that show one panel at a time. */

async function download(page: Page, name: string): Promise<Download> {
  const [file] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name, exact: true }).click()]);
  return file;
}

/** The text of every <text> element of an SVG file with its tspans joined, as a reader sees it. */
function texts(svg: string): string[] {
  return [...svg.matchAll(/<text\b[^>]*>([\s\S]*?)<\/text>/g)].map((m) => m[1]!.replace(/<tspan[^>]*\by="[^"]*"[^>]*>/g, ' ').replace(/<[^>]+>/g, '').replace(/\s+/g, ' ').trim());
}

// A PDF and two exports each: slower than a click, on a machine shared with other builds.
test.describe.configure({ timeout: 60_000 });

const pageCount = (pdf: Buffer): number => (pdf.toString('latin1').match(/\/Type\s*\/Page\b/g) ?? []).length;

test('Export SVG of Fig. 6 side by side holds both panels, both schemes and both captions in one file', async ({ page }) => {
  await openApp(page, '#fig=pitolli-6');
  await expect(page.locator('svg[aria-label="Curve editor (right)"] path.curve')).toHaveAttribute('d', /^M/);
  const svg = await readFile((await (await download(page, 'Export SVG')).path())!, 'utf8');
  expect(svg.match(/<g class="panel"/g)).toHaveLength(2);
  expect(svg.match(/<path class="curve"/g)).toHaveLength(2);
  // Flat: one <svg>, the panels translated groups. The C¹ curve (right) is a Bézier path; the C⁰ one (left) has
  // no fit within 0.1 px that can be checked, so it keeps its points.
  expect(svg.match(/<svg\b/g)).toHaveLength(1);
  expect(svg).not.toMatch(/scale\(1,\s*-1\)/);
  const curves = [...svg.matchAll(/<path class="curve" d="([^"]+)"/g)].map((m) => m[1]!);
  expect(curves[1]).toMatch(/^M[^LC]+(C[^MLC]+)+Z?$/);
  const words = texts(svg);
  expect(words).toContain('Left · Pitolli: h = 0.75, N = 2, M = 2');
  expect(words).toContain('Right · Pitolli: h = 0.75, N = 2, M = 3');
  // The captions of the paper, each under its panel (γ's subscript a tspan of its own).
  expect(words.filter((w) => w.startsWith('The C⁰-curves γh,2,2 for h = 0.75, 0.5 and 0.25'))).toHaveLength(1);
  expect(words.filter((w) => w.startsWith('The C¹-curves γh,2,3 for h = 0.75, 0.5 and 0.25'))).toHaveLength(1);
  expect(words.some((w) => w.startsWith('Pitolli Fig. 6: Curves γ'))).toBe(true);
  // The file renders on its own.
  const size = await page.evaluate(async (text) => {
    const url = URL.createObjectURL(new Blob([text], { type: 'image/svg+xml' }));
    const image = new Image();
    image.src = url;
    await image.decode();
    URL.revokeObjectURL(url);
    return image.naturalWidth;
  }, svg);
  expect(size).toBeGreaterThan(1000);
});

test('Export SVG of Fig. 7 holds both panels\' S f charts, and Export PNG both panels side by side', async ({ page }) => {
  await openApp(page, '#fig=pitolli-7');
  for (const name of ['Operator S f (left)', 'Operator S f (right)']) {
    await expect.poll(() => page.locator(`svg[aria-label="${name}"]`).evaluate((svg) => svg.querySelectorAll('path').length)).toBeGreaterThan(3);
  }
  const svg = await readFile((await (await download(page, 'Export SVG')).path())!, 'utf8');
  expect(svg.match(/<g class="panel"/g)).toHaveLength(2);
  // Each panel's own S f: S_{h,2,3} f is in the file too.
  expect(svg.match(/<g class="panel-chart"[^>]*aria-label="Operator S f \((left|right)\)"/g)).toHaveLength(2);
  // Flat: one <svg>, the panels and charts are groups.
  expect(svg.match(/<svg\b/g)).toHaveLength(1);
  const png = await readFile((await (await download(page, 'Export PNG')).path())!);
  const ratio = await page.evaluate(() => Math.min(3, Math.max(2, devicePixelRatio)));
  // Two columns of at least 480 pixels and their gaps.
  expect(png.readUInt32BE(16)).toBeGreaterThanOrEqual(Math.floor((2 * 480 + 3 * 16) * ratio));
});

test('side by side prints on one A4 landscape page; one design on one page in portrait and in landscape', async ({ page }) => {
  await openApp(page, '#fig=pitolli-6');
  await expect(page.locator('svg[aria-label="Mask coefficients (right)"] rect').first()).toBeAttached();
  await page.emulateMedia({ media: 'print' });
  const sides = await page.pdf({ format: 'A4', preferCSSPageSize: true });
  expect(pageCount(sides)).toBe(1);
  // The page is the landscape one the sheet asks for, whatever the dialog's default.
  const box = sides.toString('latin1').match(/\/MediaBox\s*\[\s*0 0 ([\d.]+) ([\d.]+)\s*\]/)!;
  expect(Number(box[1])).toBeGreaterThan(Number(box[2]));
  await expect(page.locator('svg[aria-label="Curve editor (right)"]')).toBeVisible();
  await expect(page.locator('.side-caption').nth(1)).toBeVisible();

  // Fig. 7, about S f: both panels' S f charts, above their curves, on the one page.
  await page.emulateMedia({ media: 'screen' });
  await openApp(page, '#fig=pitolli-7');
  await expect(page.locator('svg[aria-label="Operator S f (right)"] path').first()).toBeAttached();
  await page.emulateMedia({ media: 'print' });
  expect(pageCount(await page.pdf({ format: 'A4', preferCSSPageSize: true }))).toBe(1);
  for (const side of ['left', 'right']) {
    const chart = await page.locator(`svg[aria-label="Operator S f (${side})"]`).boundingBox();
    const editor = await page.locator(`svg[aria-label="Curve editor${side === 'right' ? ' (right)' : ''}"]`).boundingBox();
    expect(chart!.height, `the ${side} S f chart is drawn`).toBeGreaterThan(50);
    expect(chart!.y + chart!.height, `the ${side} S f chart stands above its curve`).toBeLessThanOrEqual(editor!.y + 1);
  }

  await page.emulateMedia({ media: 'screen' });
  await openApp(page, '#fig=pitolli-4');
  // Printed once Fig. 4 has replaced Fig. 7's two panels and drawn its charts, as a reader would.
  await expect(page.locator('svg[aria-label="Curve editor (right)"]')).toHaveCount(0);
  await expect(page.locator('svg[aria-label="Mask coefficients"] rect').first()).toBeAttached();
  await settled(page);
  await page.emulateMedia({ media: 'print' });
  for (const landscape of [false, true]) expect(pageCount(await page.pdf({ format: 'A4', landscape })), landscape ? 'landscape' : 'portrait').toBe(1);
});

test('a 560 × 315 embed side by side shows one panel at a time, with a Left / Right switch, and Open in Ripplet whole', async ({ page }) => {
  await page.setViewportSize({ width: 560, height: 315 });
  await openApp(page, '#fig=pitolli-6&embed=1');
  const switcher = page.getByRole('group', { name: 'Panel shown' });
  const left = switcher.getByRole('button', { name: 'Left', exact: true });
  const right = switcher.getByRole('button', { name: 'Right', exact: true });
  await expect(left).toHaveAttribute('aria-pressed', 'true');
  for (const button of [left, right]) {
    const b = (await button.boundingBox())!;
    expect(Math.min(b.width, b.height)).toBeGreaterThanOrEqual(24);
  }
  const open = page.getByRole('link', { name: 'Open in Ripplet' });
  const inView = async () => {
    const b = (await open.boundingBox())!;
    return b.x >= 0 && b.y >= 0 && b.x + b.width <= 560 && b.y + b.height <= 315;
  };
  const leftEditor = page.locator('svg[aria-label="Curve editor"]');
  const rightEditor = page.locator('svg[aria-label="Curve editor (right)"]');
  await expect(leftEditor).toBeVisible();
  await expect(rightEditor).toBeHidden();
  const drawn = (await leftEditor.boundingBox())!;
  expect(drawn.width).toBeGreaterThan(250);
  expect(drawn.height).toBeGreaterThan(120);
  expect(await inView()).toBe(true);
  await right.click();
  await expect(right).toHaveAttribute('aria-pressed', 'true');
  await expect(rightEditor).toBeVisible();
  await expect(leftEditor).toBeHidden();
  await expect(page.getByRole('slider', { name: 'M (right)' })).toBeVisible();
  expect(await inView()).toBe(true);
});

test('an 800 × 450 embed side by side keeps both drawings and needs no switch', async ({ page }) => {
  await page.setViewportSize({ width: 800, height: 450 });
  await openApp(page, '#fig=pitolli-6&embed=1');
  await expect(page.getByRole('group', { name: 'Panel shown' })).toBeHidden();
  for (const name of ['Curve editor', 'Curve editor (right)']) {
    const b = (await page.locator(`svg[aria-label="${name}"]`).boundingBox())!;
    expect(b.width).toBeGreaterThan(300);
    expect(b.height).toBeGreaterThan(150);
  }
  const open = (await page.getByRole('link', { name: 'Open in Ripplet' }).boundingBox())!;
  expect(open.y + open.height).toBeLessThanOrEqual(450);
});
