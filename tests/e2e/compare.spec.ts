import { readFile } from 'node:fs/promises';
import type { Locator, Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { centreOf, DEFAULT_HASH, expectMask, hashParams, openApp, pathPoints, settled, titlesOf } from './app';
import { bsplineMask, pitolliMask } from '../../src/core/index';
import { controlBoxes, horizontalOverflow, nestedScrollBoxes, overlaps, reachablePoint, WIDTHS } from './layoutChecks';
import type { Design } from '../../src/state/types';

type Ripplet = { state(): { design: Design; history: { past: readonly unknown[] } } };

const design = (page: Page): Promise<Design> => page.evaluate(() => (window as unknown as { ripplet: Ripplet }).ripplet.state().design);

/** Pitolli h = 0.5, N = 2 dyadic on the left and ternary on the right: the pair of Figs. 6 and 7. */
const PAIR = '#family=pitolli&h=0.5&N=2&M=2&compare=family:pitolli,h:0.5,N:2,M:3&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1';

const left = (page: Page): Locator => page.locator('svg[aria-label="Curve editor"]');
const right = (page: Page): Locator => page.locator('svg[aria-label="Curve editor (right)"]');
const rightMask = (page: Page) => page.locator('svg[aria-label="Mask coefficients (right)"] rect > title').allTextContents();

async function openPair(page: Page, hash = PAIR): Promise<void> {
  await openApp(page, hash);
  await expect(right(page).locator('path.curve')).toHaveAttribute('d', /^M/);
}

/** The point k (1-based) of an editor, in the editor's data coordinates, read from where its handle is drawn. */
async function handleData(page: Page, editor: Locator, k: number): Promise<[number, number]> {
  const handle = editor.locator(`[aria-label^="Control point ${k}"]`);
  const centre = await centreOf(handle);
  return editor.locator('path.curve').evaluate((path, [x, y]) => {
    const m = (path as SVGGraphicsElement).getScreenCTM()!.inverse();
    return [m.a * x + m.c * y + m.e, m.b * x + m.d * y + m.f] as [number, number];
  }, centre);
}

async function drag(page: Page, handle: Locator, dx: number, dy: number): Promise<void> {
  const [x, y] = await centreOf(handle);
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx / 2, y + dy / 2, { steps: 4 });
  await page.mouse.move(x + dx, y + dy, { steps: 4 });
  await page.mouse.up();
}

test('Compare opens a second editor beside the first, with compare= in the link; pressed again it leaves', async ({ page }) => {
  await openApp(page, DEFAULT_HASH);
  await expect(right(page)).toBeHidden();
  const button = page.getByRole('button', { name: 'Compare' });
  await expect(button).toHaveAttribute('aria-pressed', 'false');
  await button.click();
  await expect(button).toHaveAttribute('aria-pressed', 'true');
  await expect(right(page).locator('path.curve')).toHaveAttribute('d', /^M/);
  // Beside the Pitolli scheme it opens with its B-spline (h = 1), as the papers draw it for comparison.
  await expect(page.getByRole('combobox', { name: 'Scheme (right)' })).toHaveValue('bspline');
  await expectMask(page, pitolliMask(0.5, 2, 3));
  await expect.poll(() => rightMask(page)).toEqual(titlesOf(bsplineMask(2, 3)));
  await expect.poll(async () => (await hashParams(page)).get('compare')).toBe('family:bspline,N:2,M:3');

  const a = (await left(page).boundingBox())!;
  const b = (await right(page).boundingBox())!;
  expect(b.x, 'the second editor stands right of the first').toBeGreaterThanOrEqual(a.x + a.width);
  expect(Math.abs(b.y - a.y), 'at the same height').toBeLessThan(2);
  expect(Math.abs(b.width - a.width), 'and as wide').toBeLessThan(2);
  await expect(page.getByText('Left · Pitolli: h = 0.5, N = 2, M = 3')).toBeVisible();
  await expect(page.getByText('Right · B-spline: N = 2, M = 3')).toBeVisible();

  await button.click();
  await expect(right(page)).toBeHidden();
  await expect(page.locator('svg.editor-canvas:visible')).toHaveCount(1);
  await expect.poll(async () => (await hashParams(page)).has('compare')).toBe(false);
  await expect(page.getByText('Left · Pitolli', { exact: false })).toBeHidden();
});

// One load of the pair for what starts from it: the checks of the link read it, the export writes it, and each drag is undone.
test('a compare= link opens both editors, each with its own scheme, φ and mask; Export JSON writes the second scheme; a drag in either editor moves the point in both', async ({ page }) => {
  test.setTimeout(90_000);
  await openPair(page);
  await test.step('a compare= link opens both editors, each with its own scheme, φ and mask', async () => {
    await expect(page.getByRole('combobox', { name: 'Scheme', exact: true })).toHaveValue('pitolli');
    await expect(page.getByRole('slider', { name: 'M', exact: true })).toHaveValue('2');
    await expect(page.getByRole('slider', { name: 'M (right)', exact: true })).toHaveValue('3');
    await expectMask(page, pitolliMask(0.5, 2, 2));
    await expect.poll(() => rightMask(page)).toEqual(titlesOf(pitolliMask(0.5, 2, 3)));
    await expect(page.getByRole('img', { name: 'Refinable function (right)' })).toHaveAccessibleDescription(/support \[0, 3\]/);
    await expect(page.getByRole('region', { name: 'Properties (right)' })).toContainText('Pitolli: h = 0.5, N = 2, M = 3');
    // Two different schemes on one polygon: two different curves.
    const curves = await Promise.all([left(page), right(page)].map((svg) => svg.locator('path.curve').getAttribute('d')));
    expect(curves[0]).not.toBe(curves[1]);
  });
  await test.step('Export JSON writes the second scheme and its own curve', async () => {
    const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Export JSON', exact: true }).click()]);
    const file = JSON.parse(await readFile((await download.path())!, 'utf8'));
    expect(file.scheme).toEqual({ family: 'pitolli', h: 0.5, N: 2, M: 2 });
    expect(file.compare.scheme).toEqual({ family: 'pitolli', h: 0.5, N: 2, M: 3 });
    expect(file.compare.dilation).toBe(3);
    expect(file.compare.mask).toEqual(Array.from(pitolliMask(0.5, 2, 3).coefficients));
    expect(file.compare.curve.length).toBeGreaterThan(10);
  });
  for (const [which, editor] of [['first', left], ['second', right]] as const) {
    await test.step(`a drag in the ${which} editor moves the point in both`, async () => {
      const curvesBefore = await Promise.all([left(page), right(page)].map((svg) => svg.locator('path.curve').getAttribute('d')));
      await drag(page, editor(page).locator('[aria-label^="Control point 3"]'), 60, 40);
      await expect.poll(async () => (await design(page)).points[2]).not.toEqual([0.5, 0.6667]);
      const moved = (await design(page)).points[2]!;
      for (const svg of [left(page), right(page)]) {
        await expect.poll(async () => {
          const [x, y] = await handleData(page, svg, 3);
          return Math.hypot(x - moved[0], y - moved[1]);
        }).toBeLessThan(0.01);
      }
      // A handle follows the design at once; a curve, when its frame is computed (the second side's by its worker).
      for (const [k, svg] of [left(page), right(page)].entries()) {
        await expect.poll(() => svg.locator('path.curve').getAttribute('d'), `curve ${k + 1} redrawn`).not.toBe(curvesBefore[k]);
      }
      // The drag is one undo step, for both editors.
      await page.getByRole('button', { name: 'Undo', exact: true }).click();
      await expect.poll(async () => (await design(page)).points[2]).toEqual([0.5, 0.6667]);
    });
  }
});

test('the right editor’s sliders and selector change its scheme only, and Undo and Redo cover them', async ({ page }) => {
  await openPair(page);
  const rightSlider = page.getByRole('slider', { name: 'h (right)', exact: true });
  const point = await reachablePoint(rightSlider, 0.95);
  expect(point.hit).toBe(true);
  await page.mouse.click(point.x, point.y);
  await expect.poll(async () => ((await design(page)).compare as { h: number }).h).toBeGreaterThan(1.5);
  expect((await design(page)).scheme).toEqual({ family: 'pitolli', h: 0.5, N: 2, M: 2 });
  const h = ((await design(page)).compare as { h: number }).h;
  await expect.poll(async () => (await hashParams(page)).get('compare')).toBe(`family:pitolli,h:${h},N:2,M:3`);

  await page.getByRole('combobox', { name: 'Scheme (right)' }).selectOption('bspline');
  await expect.poll(() => rightMask(page)).toEqual(titlesOf(bsplineMask(2, 3)));
  await expectMask(page, pitolliMask(0.5, 2, 2));

  const undo = page.getByRole('button', { name: 'Undo', exact: true });
  await undo.click();
  await undo.click();
  await expect.poll(async () => (await design(page)).compare).toEqual({ family: 'pitolli', h: 0.5, N: 2, M: 3 });
  await page.getByRole('button', { name: 'Redo', exact: true }).click();
  await expect.poll(async () => (await design(page)).compare).toEqual({ family: 'pitolli', h, N: 2, M: 3 });
});

test('a malformed compare= says what is wrong and opens the design in one editor', async ({ page }) => {
  await openApp(page, '#family=bspline&N=3&M=2&compare=family:pitolli,h:0.5,N:2,M:7&pts=0,0;2,0;2,1;0,1');
  await expect(page.locator('.notice-status')).toContainText('The link’s compare= was not applied, so the design opened in one editor: compare: M must be a whole number from 2 to 3; 7 is too large.');
  expect(await design(page)).toEqual({ scheme: { family: 'bspline', N: 3, M: 2 }, points: [[0, 0], [2, 0], [2, 1], [0, 1]], closed: true, ends: 'free', level: 'auto' });
  await expect(right(page)).toBeHidden();
  await expect(page.getByRole('button', { name: 'Compare' })).toHaveAttribute('aria-pressed', 'false');
});

test.describe('on a phone', () => {
  test.use({ viewport: { width: 390, height: 844 } });

  test('the two drawings stand one under the other, then each editor’s sliders, then each one’s φ and mask', async ({ page }) => {
    await openPair(page);
    const top = async (locator: Locator) => (await locator.boundingBox())!.y;
    const order = [
      await top(left(page)),
      await top(right(page)),
      await top(page.getByRole('slider', { name: 'h', exact: true })),
      await top(page.getByRole('slider', { name: 'h (right)', exact: true })),
      await top(page.getByRole('img', { name: 'Refinable function', exact: true })),
      await top(page.getByRole('img', { name: 'Mask coefficients', exact: true })),
      await top(page.getByRole('img', { name: 'Refinable function (right)', exact: true })),
      await top(page.getByRole('img', { name: 'Mask coefficients (right)', exact: true })),
      await top(page.locator('.lessons')),
    ];
    expect([...order].sort((a, b) => a - b)).toEqual(order);
    const a = (await left(page).boundingBox())!;
    const b = (await right(page).boundingBox())!;
    expect(Math.abs(b.width - a.width)).toBeLessThan(2);
    // Scrolled to the second drawing, both drawings are on the screen at once: a drag is seen in both.
    await page.evaluate((y) => window.scrollTo(0, y), a.y - 8);
    for (const editor of [left(page), right(page)]) await expect(editor).toBeInViewport({ ratio: 0.9 });
    // The second editor's points can be reached and dragged on a phone too.
    const handle = right(page).locator('[aria-label^="Control point 1"]');
    expect((await reachablePoint(handle)).hit).toBe(true);
    await drag(page, handle, 20, 20);
    await expect.poll(async () => (await design(page)).points[0]).not.toEqual([0, 0]);
  });
});

for (const viewport of WIDTHS) {
  test(`side by side at ${viewport.width} px: nothing overlaps, nothing scrolls, every slider and selector can be used`, async ({ page }) => {
    await page.setViewportSize(viewport);
    await openPair(page);
    expect(await horizontalOverflow(page)).toBeLessThanOrEqual(0);
    expect(await nestedScrollBoxes(page)).toEqual([]);
    expect(overlaps(await controlBoxes(page))).toEqual([]);
    const [a, b] = [(await left(page).boundingBox())!, (await right(page).boundingBox())!];
    for (const box of [a, b]) expect(box.width).toBeGreaterThan(viewport.width >= 600 ? 250 : 0.8 * viewport.width);
    if (viewport.width >= 600) {
      expect(b.x, 'left beside right').toBeGreaterThanOrEqual(a.x + a.width);
      expect(Math.abs(b.y - a.y)).toBeLessThan(2);
    }
    if (viewport.width >= 1200) {
      for (const box of [a, b]) expect(box.y + box.height, 'the drawings end on the first screen').toBeLessThanOrEqual(viewport.height);
      for (const name of ['h', 'h (right)']) await expect(page.getByRole('slider', { name, exact: true }), `${name} beside the drawings`).toBeInViewport();
    }
    for (const name of ['h', 'N', 'M', 'h (right)', 'N (right)', 'M (right)']) {
      expect((await reachablePoint(page.getByRole('slider', { name, exact: true }))).hit, name).toBe(true);
    }
    for (const name of ['Scheme', 'Scheme (right)']) {
      const select = page.getByRole('combobox', { name, exact: true });
      expect((await reachablePoint(select)).hit, name).toBe(true);
      // The scheme's name is not cut off by a narrow column.
      expect(await select.evaluate((element) => element.scrollWidth <= element.clientWidth + 1), name).toBe(true);
    }
    for (const editor of [left(page), right(page)]) {
      for (const k of [1, 3, 5]) expect((await reachablePoint(editor.locator(`[aria-label^="Control point ${k}"]`))).hit, `point ${k}`).toBe(true);
    }
  });
}

test.describe('embedded in an 800 × 450 frame', () => {
  test.use({ viewport: { width: 800, height: 450 } });

  test('both drawings stand side by side with their sliders under them, and nothing scrolls', async ({ page }) => {
    await openPair(page, `${PAIR}&embed=1`);
    const [a, b] = [(await left(page).boundingBox())!, (await right(page).boundingBox())!];
    expect(b.x).toBeGreaterThanOrEqual(a.x + a.width);
    expect(Math.abs(b.y - a.y)).toBeLessThan(2);
    expect(a.width * a.height + b.width * b.height, 'the drawings take half the frame').toBeGreaterThan(0.45 * 800 * 450);
    expect(await page.evaluate(() => document.documentElement.scrollHeight)).toBeLessThanOrEqual(450);
    expect(await nestedScrollBoxes(page)).toEqual([]);
    expect(overlaps(await controlBoxes(page))).toEqual([]);
    for (const name of ['Scheme', 'h', 'N', 'M', 'Scheme (right)', 'h (right)', 'N (right)', 'M (right)']) {
      await expect(page.getByRole(name.startsWith('Scheme') ? 'combobox' : 'slider', { name, exact: true }), name).toBeInViewport({ ratio: 1 });
    }
    await expect(page.getByRole('link', { name: 'Open in Ripplet' })).toBeInViewport();
    await expect(page.getByRole('button', { name: 'Close right editor' })).toBeHidden();
  });
});

test('presentation mode shows both editors side by side, filling the screen', async ({ page }) => {
  await openPair(page, `${PAIR}&present=1`);
  const a = (await left(page).boundingBox())!;
  const b = (await right(page).boundingBox())!;
  expect(b.x).toBeGreaterThanOrEqual(a.x + a.width);
  expect(Math.abs(b.y - a.y)).toBeLessThan(2);
  expect(a.width * a.height + b.width * b.height, 'the drawings take most of the screen').toBeGreaterThan(0.45 * 1280 * 800);
  expect(a.y + a.height).toBeLessThanOrEqual(800);
  await expect(page.getByRole('slider', { name: 'h', exact: true })).toBeInViewport();
  await expect(page.getByRole('slider', { name: 'h (right)', exact: true })).toBeInViewport();
  const button = page.getByRole('button', { name: 'Compare' });
  await expect(button).toHaveAttribute('aria-pressed', 'true');
  await button.click();
  await expect(right(page)).toBeHidden();
  expect((await left(page).boundingBox())!.width).toBeGreaterThan(0.6 * 1280);
});

test('the second editor draws again after its worker crashes', async ({ page }) => {
  await openPair(page);
  await page.evaluate(() => (window as unknown as { ripplet: { crashCompareWorker(): void } }).ripplet.crashCompareWorker());
  await expect(page.getByRole('alert')).toContainText('Right editor: The computation stopped unexpectedly and was restarted.');
  const before = await right(page).locator('path.curve').getAttribute('d');
  await page.getByRole('slider', { name: 'N (right)', exact: true }).fill('3');
  await expect.poll(() => right(page).locator('path.curve').getAttribute('d')).not.toBe(before);
  expect(pathPoints((await right(page).locator('path.curve').getAttribute('d'))!).length).toBeGreaterThan(10);
  await expect(left(page).locator('path.curve')).toHaveAttribute('d', /^M/);
});

const caption = (page: Page, side: 'stage' | 'second-stage') => page.locator(side === 'stage' ? '.stage:not(.second-stage) > .side-caption' : '.second-stage > .side-caption');

for (const [number, leftScheme, rightScheme] of [
  [3, { family: 'bspline', N: 2, M: 2 }, { family: 'bspline', N: 2, M: 3 }],
  [6, { family: 'pitolli', h: 0.75, N: 2, M: 2 }, { family: 'pitolli', h: 0.75, N: 2, M: 3 }],
  [7, { family: 'pitolli', h: 0.5, N: 2, M: 2 }, { family: 'pitolli', h: 0.5, N: 2, M: 3 }],
] as const) {
  test(`Pitolli Fig. ${number} opens left beside right, each side with its caption`, async ({ page }) => {
    await openApp(page, DEFAULT_HASH);
    await page.getByRole('button', { name: `Pitolli Fig. ${number}`, exact: true }).click();
    await expect(right(page).locator('path.curve')).toHaveAttribute('d', /^M/);
    // The second editor's legend and strip arrive in chunks of their own: measure the page once it is whole.
    await settled(page);
    const opened = await design(page);
    expect(opened.scheme).toEqual(leftScheme);
    expect(opened.compare).toEqual(rightScheme);
    const [a, b] = [(await left(page).boundingBox())!, (await right(page).boundingBox())!];
    expect(b.x, 'the right panel stands right of the left one').toBeGreaterThanOrEqual(a.x + a.width);
    expect(Math.abs(b.y - a.y)).toBeLessThan(2);
    for (const side of ['stage', 'second-stage'] as const) {
      const text = caption(page, side);
      await expect(text).toBeVisible();
      const box = (await text.boundingBox())!;
      // The drawing's frame: the canvas and, under it, the editor's legend.
      const drawing = (await (side === 'stage' ? left(page) : right(page)).locator('xpath=..').boundingBox())!;
      expect(box.y, 'the caption stands right under its drawing').toBeGreaterThanOrEqual(drawing.y + drawing.height - 1);
      expect(box.y).toBeLessThan(drawing.y + drawing.height + 40);
      expect(Math.abs(box.x - drawing.x)).toBeLessThan(4);
    }
    await expect(caption(page, 'stage')).toContainText(number === 3 ? 'Chaikin' : number === 6 ? 'C⁰-curves' : 'S');
    await expect(caption(page, 'second-stage')).toContainText(number === 3 ? 'ternary' : number === 6 ? 'C¹-curves' : 'S');
    const params = await hashParams(page);
    expect(params.get('compare')).toBe(rightScheme.family === 'bspline' ? 'family:bspline,N:2,M:3' : `family:pitolli,h:${rightScheme.h},N:2,M:3`);
    expect(params.get('fig')).toBe(`pitolli-${number}`);
    // One undo step back to the design before the figure, in one editor.
    await page.getByRole('button', { name: 'Undo', exact: true }).click();
    await expect(right(page)).toBeHidden();
  });
}

test('fig=pitolli-6 alone in a link opens Fig. 6 side by side; its right part alone opens in one editor', async ({ page }) => {
  await openApp(page, '#fig=pitolli-6');
  await expect(right(page).locator('path.curve')).toHaveAttribute('d', /^M/);
  expect((await design(page)).compare).toEqual({ family: 'pitolli', h: 0.75, N: 2, M: 3 });
  await expect(caption(page, 'second-stage')).toContainText('C¹-curves γh,2,3');
  await expect(caption(page, 'second-stage').locator('sub').first()).toHaveText('h,2,3');

  await openApp(page, '#fig=pitolli-6/right');
  await expect(left(page).locator('path.curve')).toHaveAttribute('d', /^M/);
  await expect(right(page)).toBeHidden();
  expect((await design(page)).scheme).toEqual({ family: 'pitolli', h: 0.75, N: 2, M: 3 });
  await expect(caption(page, 'stage')).toBeHidden();
});

test('Fig. 6 side by side in presentation mode: each caption under its drawing, both on the screen', async ({ page }) => {
  await openApp(page, '#fig=pitolli-6&present=1');
  await expect(right(page).locator('path.curve')).toHaveAttribute('d', /^M/);
  const [a, b] = [(await left(page).boundingBox())!, (await right(page).boundingBox())!];
  expect(b.x).toBeGreaterThanOrEqual(a.x + a.width);
  for (const [side, drawing] of [['stage', a], ['second-stage', b]] as const) {
    await expect(caption(page, side)).toBeInViewport();
    const box = (await caption(page, side).boundingBox())!;
    expect(box.y).toBeGreaterThanOrEqual(drawing.y + drawing.height - 1);
    expect(Math.abs(box.x - drawing.x)).toBeLessThan(4);
  }
  expect(overlaps(await controlBoxes(page))).toEqual([]);
});
