import { test, expect } from './fixtures';
import { controlPoint, openApp, settled, slider } from './app';
import { backgroundPoint, controlBoxes, horizontalOverflow, nestedScrollBoxes, overlaps, reachablePoint, WIDTHS } from './layoutChecks';

const state = (page: import('@playwright/test').Page) =>
  page.evaluate(() => (window as unknown as { ripplet: { state(): { design: { scheme: Record<string, unknown>; points: number[][] } } } }).ripplet.state().design);

for (const viewport of WIDTHS) {
  test.describe(`at ${viewport.width} × ${viewport.height}`, () => {
    test.use({ viewport });

    // One page load for the four: the layout checks only read it, and each drag test changes what the next does not look at.
    test('nothing scrolls sideways, nothing overlaps, one column below 900 px; every control point, slider and the scheme selector can be reached and used', async ({ page }) => {
      test.setTimeout(90_000);
      await test.step('nothing scrolls sideways and no control or chart overlaps another', async () => {
        await openApp(page);
        await expect(page.locator('svg[aria-label="Mask coefficients"] rect').first()).toBeAttached();
        // The strip under the drawing comes with the non-visual chunk, after the first draw; the drawing refits to it.
        await settled(page);
        expect(await horizontalOverflow(page), 'the page is wider than the window').toBeLessThanOrEqual(0);
        const boxes = await controlBoxes(page);
        expect(boxes.length, 'the page has its controls').toBeGreaterThan(20);
        expect(overlaps(boxes)).toEqual([]);
      });
      if (viewport.width < 900) {
        await test.step('one column with no scroll box inside the page: the page is the only thing that scrolls', async () => {
          expect(await nestedScrollBoxes(page)).toEqual([]);
          // Reading order, top to bottom: the editor, the sliders, φ and the mask, then the rest.
          const top = async (selector: string) => (await page.locator(selector).first().boundingBox())!.y;
          const order = [await top('.editor'), await top('input[type="range"]'), await top('svg[aria-label="Refinable function"]'),
            await top('svg[aria-label="Mask coefficients"]'), await top('.properties'), await top('.lessons')];
          expect([...order].sort((a, b) => a - b)).toEqual(order);
        });
      }
      await test.step('every control point can be reached and dragged', async () => {
        const count = (await state(page)).points.length;
        for (let k = 1; k <= count; k++) {
          const before = (await state(page)).points[k - 1]!;
          const point = await reachablePoint(controlPoint(page, k));
          expect(point.hit, `control point ${k} is on screen and not covered`).toBe(true);
          await page.mouse.move(point.x, point.y);
          await page.mouse.down();
          await page.mouse.move(point.x + 12, point.y + 9, { steps: 4 });
          await page.mouse.up();
          await expect.poll(async () => (await state(page)).points[k - 1], `control point ${k} moved`).not.toEqual(before);
        }
      });
      await test.step('every slider can be reached and dragged by the pointer, and the scheme selector used', async () => {
        for (const [name, share, expected] of [['h', 0.9, (v: number) => v > 0.5], ['N', 0.95, (v: number) => v > 2], ['M', 0.02, (v: number) => v === 2]] as const) {
          const input = slider(page, name);
          const point = await reachablePoint(input, share);
          expect(point.hit, `slider ${name} is on screen and not covered`).toBe(true);
          await page.mouse.click(point.x, point.y);
          await expect.poll(async () => expected(Number(await input.inputValue())), `slider ${name} moved`).toBe(true);
          await expect.poll(async () => expected(Number((await state(page)).scheme[name])), `the scheme's ${name} followed`).toBe(true);
        }
        const scheme = page.getByRole('combobox', { name: 'Scheme' });
        const point = await reachablePoint(scheme);
        expect(point.hit, 'the scheme selector is on screen and not covered').toBe(true);
        await scheme.selectOption('bspline');
        await expect.poll(async () => (await state(page)).scheme.family).toBe('bspline');
      });
    });
  });
}

test.describe('on a touch screen, 390 × 844', () => {
  test.use({ viewport: { width: 390, height: 844 }, hasTouch: true, isMobile: true });

  /** One touch sequence through Chrome's real input pipeline: fingers down, moved in steps, lifted. */
  async function gesture(page: import('@playwright/test').Page, from: number[][], by: number[][], steps = 10): Promise<void> {
    const cdp = await page.context().newCDPSession(page);
    const at = (i: number) => from.map(([x, y], id) => ({ id, x: x! + (by[id]![0]! * i) / steps, y: y! + (by[id]![1]! * i) / steps }));
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchStart', touchPoints: at(0) });
    for (let i = 1; i <= steps; i++) await cdp.send('Input.dispatchTouchEvent', { type: 'touchMove', touchPoints: at(i) });
    await cdp.send('Input.dispatchTouchEvent', { type: 'touchEnd', touchPoints: [] });
    await cdp.detach();
  }
  const view = (page: import('@playwright/test').Page) => page.locator('svg.editor-canvas g.data').getAttribute('transform');

  test('one finger on the drawing away from the points scrolls the page, and leaves the drawing as it was', async ({ page }) => {
    await openApp(page);
    const start = await backgroundPoint(page, 0.92);
    const [before, points] = [await view(page), (await state(page)).points];
    const scrolled = await page.evaluate(() => scrollY);
    await gesture(page, [[start.x, start.y]], [[0, -240]]);
    await expect.poll(() => page.evaluate(() => scrollY)).toBeGreaterThan(scrolled + 100);
    expect(await view(page)).toBe(before);
    expect((await state(page)).points).toEqual(points);
  });

  test('one finger on a control point drags it, and the page stays put', async ({ page }) => {
    await openApp(page);
    const before = (await state(page)).points[2]!;
    const point = await reachablePoint(controlPoint(page, 3));
    const scrolled = await page.evaluate(() => scrollY);
    await gesture(page, [[point.x, point.y]], [[-40, 60]]);
    await expect.poll(async () => (await state(page)).points[2]).not.toEqual(before);
    const after = (await state(page)).points[2]!;
    expect(after[0]!, 'dragged left').toBeLessThan(before[0]!);
    expect(after[1]!, 'dragged down: y is up in the data').toBeLessThan(before[1]!);
    expect(await page.evaluate(() => scrollY)).toBe(scrolled);
  });

  test('two fingers spreading apart zoom the drawing, and the page stays put', async ({ page }) => {
    await openApp(page);
    const { x: cx, y: cy } = await backgroundPoint(page, 0.9);
    const scale = async () => Number(/matrix\(([^,]+)/.exec((await view(page)) ?? '')?.[1]);
    const before = await scale();
    const scrolled = await page.evaluate(() => scrollY);
    await gesture(page, [[cx - 30, cy], [cx + 30, cy]], [[-80, 0], [80, 0]]);
    await expect.poll(scale).toBeGreaterThan(before * 1.5);
    expect(await page.evaluate(() => scrollY)).toBe(scrolled);
  });
});

test('the view is fitted again when the window is resized, as long as the user has not moved it', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await openApp(page);
  const frame = async () => {
    const editor = (await page.locator('svg.editor-canvas').boundingBox())!;
    const curve = (await page.locator('svg.editor-canvas path.curve').boundingBox())!;
    return { editor, curve };
  };
  const inside = ({ editor, curve }: Awaited<ReturnType<typeof frame>>) =>
    curve.x >= editor.x && curve.y >= editor.y && curve.x + curve.width <= editor.x + editor.width + 0.5 && curve.y + curve.height <= editor.y + editor.height + 0.5;
  await page.setViewportSize({ width: 390, height: 844 });
  await expect.poll(async () => inside(await frame()), 'the curve fits the narrow editor').toBe(true);
  const narrow = await frame();
  // The fitted drawing fills the editor's width but for the fit margin.
  expect(narrow.curve.width).toBeGreaterThan(narrow.editor.width * 0.6);
  await page.setViewportSize({ width: 1920, height: 1080 });
  await expect.poll(async () => (await frame()).curve.height, 'the drawing grows with the editor').toBeGreaterThan(narrow.curve.height * 1.05);
  expect(inside(await frame())).toBe(true);
});
