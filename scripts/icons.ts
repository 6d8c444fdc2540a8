// Draws the app's icons from the app's own mathematics: the limit curve of the paper's polygon Π_c under the
// Pitolli scheme h = 0.5, N = 2, M = 3, over its dashed control polygon. Writes public/icons/icon.svg, then renders
// the PNG sizes a web app manifest and a home screen need with the test suite's Chromium.
// Usage: npx tsx scripts/icons.ts   (rerun only when the design of the icon changes; the outputs are committed)
import { writeFileSync } from 'node:fs';
import { chromium } from '@playwright/test';
import { limitPoints, pitolliMask } from '../src/core/index';

const PI_C = [0, 0, 1, 0, 0.5, 2 / 3, 1, 1, 0, 1];
const BLUE = '#1d4ed8';
const AMBER = '#fbbf24';
const WHITE = '#ffffff';

/** The icon on a size × size canvas; `inset` is the share of each side left empty (a maskable icon needs 10 %). */
function iconSvg(size: number, inset: number, rounded: boolean): string {
  const curve = limitPoints(new Float64Array(PI_C), pitolliMask(0.5, 2, 3), 4, { closed: true });
  const box = size * (1 - 2 * inset) * 0.62;
  const left = (size - box) / 2;
  const top = (size - box) / 2;
  const at = (x: number, y: number): string => `${(left + x * box).toFixed(1)},${(top + (1 - y) * box).toFixed(1)}`;
  const path = (xy: ArrayLike<number>): string => {
    const parts: string[] = [];
    for (let i = 0; i + 1 < xy.length; i += 2) parts.push(`${i === 0 ? 'M' : 'L'}${at(xy[i]!, xy[i + 1]!)}`);
    return `${parts.join('')}Z`;
  };
  const dots = [];
  for (let i = 0; i < PI_C.length; i += 2) {
    const [x, y] = at(PI_C[i]!, PI_C[i + 1]!).split(',');
    dots.push(`<circle cx="${x}" cy="${y}" r="${(size * 0.028).toFixed(1)}"/>`);
  }
  return [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${size}" height="${size}" viewBox="0 0 ${size} ${size}">`,
    `<rect width="${size}" height="${size}" rx="${rounded ? size * 0.19 : 0}" fill="${BLUE}"/>`,
    `<path d="${path(PI_C)}" fill="none" stroke="${AMBER}" stroke-width="${size * 0.014}" stroke-dasharray="${size * 0.03} ${size * 0.02}"/>`,
    `<path d="${path(curve)}" fill="none" stroke="${WHITE}" stroke-width="${size * 0.04}" stroke-linejoin="round"/>`,
    `<g fill="${BLUE}" stroke="${AMBER}" stroke-width="${size * 0.014}">${dots.join('')}</g>`,
    '</svg>',
    '',
  ].join('\n');
}

const outputs: { file: string; size: number; inset: number; rounded: boolean }[] = [
  // The page's favicon is a PNG: Chromium draws an SVG favicon again on the page's main thread whenever the
  // link in the address bar changes, which the app does on every edit.
  { file: 'icon-32.png', size: 32, inset: 0, rounded: true },
  { file: 'icon-48.png', size: 48, inset: 0, rounded: true },
  { file: 'icon-192.png', size: 192, inset: 0, rounded: true },
  { file: 'icon-512.png', size: 512, inset: 0, rounded: true },
  { file: 'icon-maskable-512.png', size: 512, inset: 0.1, rounded: false },
  { file: 'apple-touch-icon.png', size: 180, inset: 0.04, rounded: false },
];

writeFileSync('public/icons/icon.svg', iconSvg(512, 0, true));
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium',
  args: ['--headless', '--no-sandbox', '--disable-gpu'],
});
for (const { file, size, inset, rounded } of outputs) {
  const page = await browser.newPage({ viewport: { width: size, height: size } });
  await page.setContent(`<body style="margin:0">${iconSvg(size, inset, rounded)}</body>`);
  await page.screenshot({ path: `public/icons/${file}`, omitBackground: true });
  await page.close();
}
await browser.close();
