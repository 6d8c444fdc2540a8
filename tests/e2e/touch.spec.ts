import type { Locator, Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { DEFAULT_HASH, openApp, settled, slider, type XY } from './app';
import { iframe, startHostSite } from './hostPage';
import { centreOnScreen, count, emptySpot, handleCentre, inputLog, penStroke, recordInput, scrollY, touchFrames, touchGesture, TOUCH_DEVICES } from './touch';

// Real touch through CDP (touch.ts); every test counts what the finger changed, and that the browser did not take
// the touch for a scroll (no pointercancel, window.scrollY unchanged).

const editor = (page: Page, name = 'Curve editor'): Locator => page.locator(`svg[aria-label="${name}"]`);
const handle = (svg: Locator, k: number): Locator => svg.locator(`.handle[data-index="${k - 1}"]`);
const PAIR = '#family=pitolli&h=0.5&N=2&M=2&compare=family:pitolli,h:0.5,N:2,M:3&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1';
const FOUR_POINT = '#family=custom&M=2&a=-1/16,0,9/16,1,9/16,0,-1/16&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1';

/** The distance between the drawn points 1 and 2: it grows as the view zooms in. */
async function spacing(svg: Locator): Promise<number> {
  const [[ax, ay], [bx, by]] = [await handleCentre(handle(svg, 1)), await handleCentre(handle(svg, 2))];
  return Math.hypot(bx - ax, by - ay);
}

/** Drags a handle by one finger and returns how far its drawn centre moved, checking the page neither scrolled nor cancelled it. */
async function dragHandle(page: Page, target: Locator, by: XY): Promise<XY> {
  const start = await centreOnScreen(target);
  const [before, scrolled, label, cancels] = await Promise.all([
    handleCentre(target), scrollY(page), target.getAttribute('aria-label'), inputLog(page).then((log) => count(log, 'pointercancel')),
  ]);
  await touchGesture(page, [start], [by]);
  await expect(target, 'the point in the state moved').not.toHaveAttribute('aria-label', label ?? '');
  const [after, log, scrolledTo] = await Promise.all([handleCentre(target), inputLog(page), scrollY(page)]);
  expect(count(log, 'pointercancel'), 'no pointercancel').toBe(cancels);
  expect(scrolledTo, 'the page did not scroll').toBe(scrolled);
  return [after[0] - before[0], after[1] - before[1]];
}

for (const device of TOUCH_DEVICES) {
  test.describe(`touch at ${device.viewport.width} × ${device.viewport.height}`, () => {
    test.use(device);
    test.beforeEach(({ page }) => recordInput(page));

    test('one finger drags a control point 100 px in each of four directions: it follows, with no scroll and no pointercancel', async ({ page }) => {
      await openApp(page, DEFAULT_HASH);
      // The chunks after the first frame may still move the layout: the finger goes where the point stays.
      await settled(page);
      const point = handle(editor(page), 3);
      const moves = [0, 0, 0, 0];
      for (const [i, by] of ([[100, 0], [0, 100], [-100, 0], [0, -100]] as const).entries()) {
        const [dx, dy] = await dragHandle(page, point, by);
        moves[i] = by[0] !== 0 ? dx * Math.sign(by[0]) : dy * Math.sign(by[1]);
        expect(Math.abs(by[0] !== 0 ? dy : dx), 'no drift across the drag').toBeLessThan(5);
      }
      for (const moved of moves) expect(moved).toBeGreaterThanOrEqual(90);
      const log = await inputLog(page);
      expect(count(log, 'pointermove'), 'every move reached the page').toBeGreaterThanOrEqual(4 * 9);
      expect(count(log, 'pointerup')).toBe(4);
    });

    test('on a coarse pointer a handle takes a touch 44 px across, and its dot keeps the size it has for a mouse', async ({ page, browser }) => {
      await openApp(page, DEFAULT_HASH);
      expect(await page.evaluate(() => matchMedia('(pointer: coarse)').matches)).toBe(true);
      const point = handle(editor(page), 3);
      const box = (await point.boundingBox())!;
      expect(Math.min(box.width, box.height)).toBeGreaterThanOrEqual(44);
      const dotSizes = (p: Page) => p.evaluate(() => ['.handle-dots-edge', '.handle-dots-fill', '.handle-selected'].map((selector) => {
        const style = getComputedStyle(document.querySelector(`svg.editor-canvas ${selector}`)!);
        return `${style.strokeWidth} ${style.r}`;
      }));
      const mouse = await browser.newPage({ viewport: device.viewport });
      await openApp(mouse, DEFAULT_HASH);
      expect(await dotSizes(page)).toEqual(await dotSizes(mouse));
      await mouse.close();

      // A finger 20 px beside the point's centre still takes it.
      const [x, y] = await centreOnScreen(point);
      const aside = await page.evaluate(([x, y]) => document.elementFromPoint(x, y)?.getAttribute('data-index'), [x + 20, y] as const);
      expect(aside).toBe('2');
      const before = await handleCentre(point);
      await touchGesture(page, [[x + 20, y]], [[0, 100]]);
      await expect.poll(async () => (await handleCentre(point))[1] - before[1]).toBeGreaterThanOrEqual(90);
    });

    test('one finger on the empty drawing scrolls the page; two fingers pinch-zoom and pan it', async ({ page }) => {
      await openApp(page, DEFAULT_HASH);
      // Measured once the page is whole: the Listen strip, which comes in a chunk of its own, takes room from the drawing.
      await expect(page.locator('.nonvisual-strip').first()).toBeAttached();
      await settled(page);
      const svg = editor(page);
      const a = handle(svg, 1);
      const before = await spacing(svg);
      const [x, y] = await emptySpot(svg, 100, 160);
      const scrolled = await scrollY(page);
      await touchGesture(page, [[x, y]], [[0, -150]]);
      await expect.poll(() => scrollY(page), 'one finger scrolled the page').toBeGreaterThan(scrolled + 60);
      expect(await spacing(svg), 'and left the drawing as it was').toBe(before);

      // The fling of that scroll ends before the pinch starts.
      let last = Number.NaN;
      await expect.poll(async () => last === (last = await scrollY(page)), 'the page stopped scrolling').toBe(true);
      const [px, py] = await emptySpot(svg, 100, 0);
      const pinchFrom = await scrollY(page);
      await touchGesture(page, [[px - 20, py], [px + 20, py]], [[-70, 0], [70, 0]]);
      await expect.poll(() => spacing(svg), 'spreading two fingers zoomed in').toBeGreaterThan(before * 2);
      expect(await scrollY(page), 'a pinch does not scroll the page').toBe(pinchFrom);

      // Two fingers moving together pan the drawing.
      const [qx, qy] = await emptySpot(svg, 30, 0);
      const [[ax], pinched] = [await handleCentre(a), await spacing(svg)];
      await touchGesture(page, [[qx - 25, qy], [qx + 25, qy]], [[80, 0], [80, 0]]);
      await expect.poll(async () => (await handleCentre(a))[0] - ax, 'two fingers panned').toBeGreaterThan(60);
      expect(Math.abs((await spacing(svg)) / pinched - 1), 'without zooming').toBeLessThan(0.05);
    });

    test('a second finger joining a point drag makes it a pinch: the view zooms and the point goes back', async ({ page }) => {
      await openApp(page, DEFAULT_HASH);
      const svg = editor(page);
      const before = await spacing(svg);
      const third = handle(svg, 3);
      const [tx, ty] = await centreOnScreen(third);
      const label = await third.getAttribute('aria-label');
      const other = (i: number): XY => [tx - 60 - 6 * i, ty];
      await touchFrames(page, [[[tx, ty]], [[tx + 20, ty]], ...Array.from({ length: 8 }, (_, i) => [[tx + 20 + 6 * i, ty], other(i)] as XY[])]);
      await expect.poll(() => spacing(svg), 'the second finger zoomed').toBeGreaterThan(before * 1.2);
      await expect(third, 'the point is back where it was').toHaveAttribute('aria-label', label ?? '');
    });

    test('a touch drag moves a point side by side, in either editor', async ({ page }) => {
      await openApp(page, PAIR);
      const names = ['Curve editor', 'Curve editor (right)'];
      // The right side comes in its own chunk and moves the page's layout when it does: both drawn, and still, first.
      for (const name of names) await expect(editor(page, name).locator('path.curve')).toHaveAttribute('d', /^M/);
      await settled(page);
      for (const name of names) {
        const [dx] = await dragHandle(page, handle(editor(page, name), 2), [-100, 0]);
        expect(-dx, name).toBeGreaterThanOrEqual(90);
      }
    });

    test('a touch drag moves a point in Present and in an embed', async ({ page }) => {
      for (const mode of ['present=1', 'embed=1']) {
        await openApp(page, `${DEFAULT_HASH}&${mode}`);
        const [, dy] = await dragHandle(page, handle(editor(page), 4), [0, 100]);
        expect(dy, mode).toBeGreaterThanOrEqual(90);
      }
    });

    test('a finger drags a custom mask bar: its coefficient follows, and the page stays put', async ({ page }) => {
      await openApp(page, FOUR_POINT);
      const bar = page.locator('svg[aria-label="Mask coefficients"] g.mask-coefficient[data-index="2"]');
      await expect(bar).toHaveAttribute('role', 'slider');
      const value = async () => Number(await bar.getAttribute('aria-valuenow'));
      const before = await value();
      const start = await centreOnScreen(bar.locator('rect'));
      const scrolled = await scrollY(page);
      await touchGesture(page, [start], [[0, -40]]);
      await expect.poll(value, 'dragged up, a₂ grew').toBeGreaterThan(before + 0.02);
      expect(await scrollY(page)).toBe(scrolled);
      expect(count(await inputLog(page), 'pointercancel')).toBe(0);
    });

    test('a finger draws with the Line tool and moves the h slider on its way, and the page stays put', async ({ page }) => {
      await openApp(page, DEFAULT_HASH);
      const toggle = page.getByRole('button', { name: 'Line tool', exact: true });
      // On a phone its card may start folded: open it first.
      const folded = await page.getByRole('button', { name: 'Line tool', exact: true, includeHidden: true })
        .evaluate((button) => button.closest('.fold[data-folded]')?.id ?? '');
      if (folded !== '') await page.locator(`.fold-toggle[aria-controls="${folded}"]`).tap();
      await toggle.tap();
      await expect(toggle).toHaveAttribute('aria-pressed', 'true');
      const lineFrom = await emptySpot(editor(page), 70, 0);
      const beforeLine = await scrollY(page);
      await touchGesture(page, [[lineFrom[0] - 60, lineFrom[1]]], [[120, 0]]);
      const end = async (name: string) => (await page.getByLabel(name, { exact: true }).getAttribute('transform'))?.match(/-?[\d.]+/g)?.map(Number) ?? [];
      await expect.poll(async () => (await end('Line end'))[0]! - (await end('Line start'))[0]!, 'the line is as long as the stroke').toBeGreaterThan(108);
      expect(await scrollY(page)).toBe(beforeLine);
      await toggle.tap();

      const h = slider(page, 'h');
      const [x, y] = await centreOnScreen(h);
      const hFrom = await h.inputValue();
      const atSlider = await scrollY(page);
      const width = (await h.boundingBox())!.width;
      await touchGesture(page, [[x, y]], [[-width / 3, 0]]);
      await expect.poll(() => h.inputValue()).not.toBe(hFrom);
      const values = new Set((await inputLog(page)).values);
      expect(values.size, 'h changed on the way, not only at the end').toBeGreaterThanOrEqual(5);
      expect(await scrollY(page)).toBe(atSlider);
      expect(count(await inputLog(page), 'pointercancel')).toBe(0);
    });
  });
}

test('a pen drags a control point like a mouse', async ({ page }) => {
  await recordInput(page);
  await openApp(page, DEFAULT_HASH);
  const point = handle(editor(page), 3);
  const start = await centreOnScreen(point);
  const [before, scrolled] = [await handleCentre(point), await scrollY(page)];
  await penStroke(page, start, [-100, 0]);
  await expect.poll(async () => before[0] - (await handleCentre(point))[0]).toBeGreaterThanOrEqual(90);
  const log = await inputLog(page);
  expect(count(log, 'pointermove', 'pen')).toBeGreaterThanOrEqual(9);
  expect(count(log, 'pointercancel', 'pen')).toBe(0);
  expect(await scrollY(page)).toBe(scrolled);
});

test.describe('touch in an embed framed by another site, on a tablet', () => {
  test.use(TOUCH_DEVICES[1]);

  test('one finger drags a point inside the frame, and neither the frame nor the page scrolls', async ({ page, baseURL }) => {
    await recordInput(page);
    const host = await startHostSite(baseURL!);
    try {
      // A lecture page taller than the screen, so that a scroll taken from the drag would show.
      const frame = await host.open(page, `${iframe(`${baseURL}${DEFAULT_HASH}&embed=1`, 800, 450)}<div style="height:2000px"></div>`);
      const point = handle(frame.locator('svg[aria-label="Curve editor"]'), 3);
      await expect(frame.locator('path.curve')).toHaveAttribute('d', /^M/);
      const box = (await point.boundingBox())!;
      const before = await handleCentre(point);
      const scrolled = () => Promise.all([scrollY(page), point.evaluate(() => window.scrollY)]);
      const [pageBefore, frameBefore] = await scrolled();
      await touchGesture(page, [[box.x + box.width / 2, box.y + box.height / 2]], [[0, 100]]);
      await expect.poll(async () => (await handleCentre(point))[1] - before[1]).toBeGreaterThanOrEqual(90);
      expect(await scrolled()).toEqual([pageBefore, frameBefore]);
      const log = await point.evaluate(() => (window as unknown as { touchLog: { counts: Record<string, number> } }).touchLog.counts);
      expect(log['pointercancel:touch'] ?? 0).toBe(0);
      expect(log['pointermove:touch']).toBeGreaterThanOrEqual(9);
    } finally {
      await host.close();
    }
  });
});
