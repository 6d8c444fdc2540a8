import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { openApp } from './app';
import type { Design } from '../../src/state/types';

const points = (page: Page) =>
  page.evaluate(() => (window as unknown as { ripplet: { state(): { design: Design } } }).ripplet.state().design.points);

/** Chooses an SVG file made of `text` in the Points card, as a user does with Open SVG file…. */
async function openSvg(page: Page, text: string): Promise<void> {
  await page.getByRole('button', { name: 'Set points', exact: true }).waitFor();
  await page.locator('.points-card input[type=file]').setInputFiles({ name: 'shape.svg', mimeType: 'image/svg+xml', buffer: Buffer.from(text) });
}

/** The longest gap between animation frames while `work` runs: a frozen main thread shows as a long gap. */
async function longestGap(page: Page, work: () => Promise<void>): Promise<number> {
  await page.evaluate(() => {
    const w = window as unknown as { gaps: number[]; gapRun: boolean };
    w.gaps = [];
    w.gapRun = true;
    let last = performance.now();
    const tick = (now: number) => {
      w.gaps.push(now - last);
      last = now;
      if (w.gapRun) requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  });
  await work();
  return page.evaluate(() => {
    const w = window as unknown as { gaps: number[]; gapRun: boolean };
    w.gapRun = false;
    return Math.max(...w.gaps);
  });
}

const SVG = 'xmlns="http://www.w3.org/2000/svg"';

test('an SVG file that declares entities is refused before it is parsed, at once and with the reason', async ({ page }) => {
  await openApp(page);
  const before = await points(page);
  const entity = 'x'.repeat(2000);
  const refs = '&e;'.repeat(20000);
  const bomb = `<?xml version="1.0"?><!DOCTYPE svg [<!ENTITY e "${entity}">]><svg ${SVG}><text>${refs}</text><polygon points="0,0 1,0 1,1"/></svg>`;
  const gap = await longestGap(page, async () => {
    await openSvg(page, bomb);
    await expect(page.getByRole('alert').filter({ hasText: 'declares entities' })).toBeVisible();
  });
  expect(gap).toBeLessThan(1000);
  expect(await points(page)).toEqual(before);
});

test('a plain document type without entities is read as before', async ({ page }) => {
  await openApp(page);
  const doctype = '<!DOCTYPE svg PUBLIC "-//W3C//DTD SVG 1.1//EN" "http://www.w3.org/Graphics/SVG/1.1/DTD/svg11.dtd">';
  await openSvg(page, `<?xml version="1.0"?>${doctype}<svg ${SVG}><polygon points="0,0 2,0 2,2"/></svg>`);
  // No viewBox: y is mirrored within the points' own y range [0, 2] (y up, as drawn), 2 − y.
  await expect.poll(() => points(page)).toEqual([[0, 2], [2, 2], [2, 0]]);
});

test('4,000 nested groups with transforms are read in linear time, every transform applied', async ({ page }) => {
  await openApp(page);
  const depth = 4000;
  const nested = `<svg ${SVG}>${'<g transform="translate(1,0)">'.repeat(depth)}<polygon points="0,0 1,0 1,1"/>${'</g>'.repeat(depth)}</svg>`;
  const gap = await longestGap(page, async () => {
    await openSvg(page, nested);
    // y up within the points' y range [0, 1]: 1 − y.
    await expect.poll(() => points(page)).toEqual([[depth, 1], [depth + 1, 1], [depth + 1, 0]]);
  });
  expect(gap).toBeLessThan(1000);
});
