import { mkdir, writeFile } from 'node:fs/promises';
import type { Locator, Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { openApp } from './app';
import { imageDir } from './imageDir';
import { FIGURES } from '../../src/state/figures';
import { distinctOverlays } from '../../src/state/teach/shownOverlays';

/** A figure's button name in English, as the gallery shows it ("Pitolli Fig. 4", "GPP Fig. 1"). */
const figureName = (figure: { readonly paper: string; readonly number: number }): string => `${figure.paper === 'Pitolli' ? 'Pitolli' : 'GPP'} Fig. ${figure.number}`;

/**
 * Every figure of the two papers as an image, from the built app: docs/figures/<figure>.png, shown in the README
 * beside each caption. Each image holds the views the figure shows, for every one of its panels.
 */

const OUT = imageDir('figures');
const teaching = (page: Page) => page.getByRole('region', { name: 'Teaching', exact: true });
const editor = (page: Page) => page.getByRole('region', { name: 'Editor', exact: true });
const chart = (page: Page, name: string) => page.locator(`svg[aria-label="${name}"]`);

type View = 'editor' | 'phi' | 'mask' | 'operator' | 'bbasis';

/**
 * Which views make up each figure, left to right; the iteration levels its panels show (one image each), and
 * whether each level is drawn alone (Fig. 2: the first three iterations one by one, over the limit curve).
 */
const VIEWS: Record<string, { readonly views: readonly View[]; readonly levels?: readonly number[]; readonly alone?: boolean }> = {
  'pitolli-1': { views: ['editor', 'operator'] },
  'pitolli-2': { views: ['editor'], levels: [1, 2, 3], alone: true },
  'pitolli-3': { views: ['editor'], levels: [2] },
  'pitolli-4': { views: ['mask', 'phi'] },
  'pitolli-5': { views: ['mask', 'phi'] },
  'pitolli-6': { views: ['editor'] },
  'pitolli-7': { views: ['operator'] },
  'gpp-1': { views: ['bbasis'] },
  'gpp-2': { views: ['bbasis'] },
};

function locate(page: Page, view: View): Locator {
  switch (view) {
    case 'editor':
      return editor(page);
    case 'phi':
      return chart(page, 'Refinable function');
    case 'mask':
      return chart(page, 'Mask coefficients');
    case 'operator':
      // The S f chart the panel draws first, above its editor: each part's own schemes.
      return page.locator('.panel-sf[data-panel="left"] svg');
    case 'bbasis':
      return chart(page, 'B-basis');
  }
}

/** Waits until every view of the shown part has drawn what the figure asks of it. */
async function drawn(page: Page, views: readonly View[], overlays: number): Promise<void> {
  await expect(editor(page).locator('g[data-layer="compare"] path')).toHaveCount(overlays);
  if (views.includes('operator')) await expect(locate(page, 'operator').locator('circle.sf-sample').first()).toBeVisible();
  if (views.includes('bbasis')) await expect(chart(page, 'B-basis').locator('path.bb-basis').first()).toBeVisible();
  await painted(page);
}

/** Steps the iterations to `level` and waits for its polygon. */
async function showLevel(page: Page, level: number): Promise<void> {
  const readout = page.locator('.iteration-readout');
  for (let text = await readout.textContent(); !text?.startsWith(`Level ${level} `); text = await readout.textContent()) {
    const shown = Number(/^Level (\d+)/.exec(text ?? '')?.[1] ?? 0);
    await teaching(page).getByRole('button', { name: shown > level ? 'Previous level' : 'Next level', exact: true }).click();
    // One step at a time: a second click before the readout moves on would step past the level.
    await expect(readout).not.toHaveText(text ?? '');
  }
  await expect(readout).not.toContainText('…');
  await painted(page);
}

async function painted(page: Page): Promise<void> {
  // One more frame, so that what was dispatched last is painted.
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
}

/** The title's _{…} and ^{…} (and single-character _x) as HTML sub- and superscripts. */
function scripted(title: string): string {
  const escaped = title.replace(/&/g, '&amp;').replace(/</g, '&lt;');
  return escaped
    .replace(/_\{([^{}]*)\}/g, '<sub>$1</sub>')
    .replace(/\^\{([^{}]*)\}/g, '<sup>$1</sup>')
    .replace(/_([^\s{}])/g, '<sub>$1</sub>');
}

/** The PNG of one image per view and part, set side by side under the figure's name on a white page. */
async function compose(page: Page, title: string, shots: readonly { label: string; png: Buffer }[]): Promise<Buffer> {
  // A page of its own, without the app's Content-Security-Policy.
  const cells = shots
    .map(({ label, png }) => `<figure><img src="data:image/png;base64,${png.toString('base64')}" alt=""><figcaption>${label}</figcaption></figure>`)
    .join('');
  await page.setContent(
    '<!doctype html><meta charset="utf-8"><style>body{margin:0;background:#fff;font:16px sans-serif;color:#111827}' +
      'main{display:inline-block;padding:16px}h1{font-size:18px;margin:0 0 12px}' +
      '.row{display:flex;gap:16px;align-items:flex-start}figure{margin:0}img{display:block;border:1px solid #c9ced6}' +
      `figcaption{margin-top:4px;color:#374151;font-size:14px}</style><main><h1>${title}</h1><div class="row">${cells}</div></main>`,
  );
  return page.locator('main').screenshot({ caret: 'initial' });
}

for (const figure of FIGURES) {
  test(`${figureName(figure)} is saved as figures/${figure.id}.png from the app`, async ({ page, context }) => {
    const { views, levels, alone } = VIEWS[figure.id]!;
    await page.setViewportSize({ width: 1280, height: 860 });
    await openApp(page);
    const shots: { label: string; png: Buffer }[] = [];
    for (const [index, part] of figure.parts.entries()) {
      const button = index === 0 ? figureName(figure) : part.name.charAt(0).toUpperCase() + part.name.slice(1);
      // The figure's own buttons (Left, Right) stand with its caption beside the drawing.
      await (index === 0 ? teaching(page) : page.locator('.figure-parts')).getByRole('button', { name: button, exact: true }).click();
      // A series that is the live scheme is the live curve, drawn once.
      await drawn(page, views, distinctOverlays(part.overlays, part.design.scheme).length);
      if (alone === true) await teaching(page).getByRole('checkbox', { name: 'Show each level alone', exact: true }).check();
      for (const level of levels ?? [null]) {
        if (level !== null) await showLevel(page, level);
        const label = [figure.parts.length > 1 ? part.name : '', level === null || levels!.length === 1 ? '' : `level ${level}`].filter(Boolean).join(', ');
        for (const view of views) {
          // No injected style for the caret: the app's Content-Security-Policy refuses inline style, and says so.
          shots.push({ label, png: await locate(page, view).screenshot({ caret: 'initial' }) });
        }
      }
    }
    const sheet = await context.newPage();
    const image = await compose(sheet, `${figureName(figure)}: ${scripted(figure.title)}`, shots);
    await sheet.close();
    // A PNG, as large as its views.
    expect([...image.subarray(0, 8)]).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
    expect(image.readUInt32BE(16)).toBeGreaterThan(380);
    expect(image.readUInt32BE(20)).toBeGreaterThan(200);
    await mkdir(OUT, { recursive: true });
    await writeFile(`${OUT}/${figure.id}.png`, image);
  });
}
