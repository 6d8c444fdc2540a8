import type { Locator, Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { curve, hashParams, openApp, setSlider } from './app';

/** The teaching views tell the truth, and stay true as the design changes (issue 11). */

const teaching = (page: Page) => page.getByRole('region', { name: 'Teaching', exact: true });
const editor = (page: Page) => page.locator('svg[aria-label="Curve editor"]');
const compare = (page: Page) => editor(page).locator('g[data-layer="compare"] path');
const notices = (page: Page) => page.locator('.notice');
const lessons = (page: Page) =>
  page.evaluate(() => (window as unknown as { ripplet: { state(): { teach: { lessons: { figure: string | null; sweep: number[] | null; pins: unknown[] } } } } }).ripplet.state().teach.lessons);

async function box(locator: Locator) {
  const found = await locator.boundingBox();
  if (found === null) throw new Error('no bounding box');
  return found;
}

test.describe('draw what is true', () => {
  test('the box φ (h = 0, N = 2, M = 2) is drawn as unjoined points, and the editor legend says so', async ({ page }) => {
    await openApp(page, '#family=pitolli&h=0&N=2&M=2&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1');
    await expect(curve(page)).toHaveClass(/curve-dots/);
    const d = (await curve(page).getAttribute('d')) ?? '';
    expect(d).toMatch(/h0/);
    expect(d).not.toMatch(/L/);
    await expect(page.getByRole('list', { name: 'Editor legend' })).toContainText('limit: not continuous, drawn as its exact points, unjoined');
    await expect(page.locator('svg[aria-label="Refinable function"] path.phi-line')).toHaveClass(/phi-dots/);
    await expect(page.locator('.shape-verdict')).toContainText('Not proven: φ is not continuous');
  });

  test('iterations draw the level-k polygon over the limit curve, and can hide the limit or show each level alone', async ({ page }) => {
    await openApp(page);
    await teaching(page).getByRole('button', { name: 'Pitolli Fig. 2', exact: true }).click();
    const current = editor(page).locator('g[data-layer="iterations"] path.iteration-line:not(.iteration-earlier)');
    const earlier = editor(page).locator('g[data-layer="iterations"] path.iteration-earlier');
    await expect(current).toHaveAttribute('d', /^M/);
    // Later in the document is drawn on top.
    const over = await page.evaluate(() => {
      const limit = document.querySelector('svg[aria-label="Curve editor"] path.curve')!;
      const level = document.querySelector('svg[aria-label="Curve editor"] g[data-layer="iterations"] path.iteration-line:not(.iteration-earlier)')!;
      return Boolean(limit.compareDocumentPosition(level) & Node.DOCUMENT_POSITION_FOLLOWING);
    });
    expect(over, 'the level-k polygon is drawn over the limit curve').toBe(true);
    await expect(earlier).toHaveAttribute('d', /^M/);

    await teaching(page).getByRole('checkbox', { name: 'Hide the limit curve', exact: true }).check();
    await expect(curve(page)).toHaveAttribute('visibility', 'hidden');
    await expect(page.locator('.iteration-readout')).toContainText('the limit curve is hidden');
    await teaching(page).getByRole('checkbox', { name: 'Hide the limit curve', exact: true }).uncheck();
    await expect(curve(page)).not.toHaveAttribute('visibility', 'hidden');

    await teaching(page).getByRole('checkbox', { name: 'Show each level alone', exact: true }).check();
    await expect(earlier).toHaveAttribute('d', '');
    await expect(current).toHaveAttribute('d', /^M/);
  });

  test('Fig. 1: the φ axis runs to N = 4’s support end 5, and the S f chart shows every scheme’s samples, N = 3 at the integers', async ({ page }) => {
    await openApp(page);
    await teaching(page).getByRole('button', { name: 'Pitolli Fig. 1', exact: true }).click();
    const ticks = page.locator('svg[aria-label="Refinable function"] .x-axis .tick text');
    await expect(ticks).toContainText(['0', '1', '2', '3', '4', '5']);
    const chart = page.getByRole('img', { name: 'Operator S f', exact: true });
    // On [−6, 6]: ξ_k = k + (N + 1)/2, half-integers for N = 2 and 4 (12 each), integers for N = 3 (13).
    await expect(chart.locator('circle.sf-sample[data-scheme="B-spline N = 2, M = 2"]')).toHaveCount(12);
    await expect(chart.locator('circle.sf-sample[data-scheme="B-spline N = 3, M = 2"]')).toHaveCount(13);
    await expect(chart.locator('circle.sf-sample[data-scheme="B-spline N = 4, M = 2"]')).toHaveCount(12);
  });
});

test.describe('one lifecycle for overlays', () => {
  test('a sweep of h carried from Pitolli into GPP and back stays valid, with no warning and one notice at most', async ({ page }) => {
    await openApp(page);
    await teaching(page).getByRole('button', { name: 'Sweep h', exact: true }).click();
    // Every swept h but the live one, which is the live curve, drawn once.
    const drawn = async () => {
      const { design, teach } = (await page.evaluate(() => (window as unknown as { ripplet: { state(): { design: { scheme: { h?: number } }; teach: { lessons: { sweep: number[] } } } } }).ripplet.state()));
      return teach.lessons.sweep.filter((h) => h !== design.scheme.h).length;
    };
    await expect(compare(page)).toHaveCount(3);
    const scheme = page.getByRole('combobox', { name: 'Scheme', exact: true });
    for (let k = 0; k < 3; k++) {
      await scheme.selectOption('gpp');
      await expect.poll(async () => (await compare(page).count()) === (await drawn()) && (await drawn()) >= 3).toBe(true);
      await scheme.selectOption('pitolli');
      await expect(compare(page)).toHaveCount(3);
    }
    await expect(page.locator('.notice-warning, .notice-error')).toHaveCount(0);
    expect(await notices(page).count()).toBeLessThanOrEqual(1);
    await expect(page.getByText(/could not be computed/)).toHaveCount(0);
  });

  test('Import JSON removes the previous design’s pins and sweep, says so once, and frames the new design', async ({ page }) => {
    await openApp(page);
    await teaching(page).getByRole('button', { name: 'Pin', exact: true }).click();
    await teaching(page).getByRole('button', { name: 'Sweep h', exact: true }).click();
    // The pin, and the sweep but its h = 0.5, the live curve.
    await expect(compare(page)).toHaveCount(4);
    const file = JSON.stringify({
      format: 'ripplet/1', scheme: { family: 'bspline', N: 3, M: 2 }, closed: true, ends: 'free', level: 'auto',
      controlPoints: [[100, 100], [140, 100], [140, 130], [100, 130]],
    });
    const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.getByRole('button', { name: 'Import JSON', exact: true }).click()]);
    await chooser.setFiles({ name: 'far.json', mimeType: 'application/json', buffer: Buffer.from(file) });
    await expect(compare(page)).toHaveCount(0);
    await expect(page.locator('svg[aria-label="Refinable function"] .phi-overlays path')).toHaveCount(0);
    await expect(page.locator('svg[aria-label="Mask coefficients"] .mask-reference')).toHaveCount(0);
    await expect(notices(page)).toHaveCount(1);
    await expect(notices(page)).toContainText("Opened 'far.json' (Undo goes back): 1 pin removed, the sweep of h stopped");
    const view = await box(editor(page));
    for (const k of [1, 2, 3, 4]) {
      const dot = await box(editor(page).locator(`.handle[data-index="${k - 1}"]`));
      expect(dot.x).toBeGreaterThanOrEqual(view.x);
      expect(dot.x + dot.width).toBeLessThanOrEqual(view.x + view.width);
      expect(dot.y).toBeGreaterThanOrEqual(view.y);
      expect(dot.y + dot.height).toBeLessThanOrEqual(view.y + view.height);
    }
  });

  test('Undo after opening a figure takes its caption and overlays away; Redo brings them back', async ({ page }) => {
    await openApp(page);
    await setSlider(page, 'h', 0.3);
    await teaching(page).getByRole('button', { name: 'Pitolli Fig. 4', exact: true }).click();
    await expect(page.locator('.figure-caption')).toBeVisible();
    // h = 0.5, 0.25 and the B-spline: its h = 0.75 is the live curve.
    await expect(compare(page)).toHaveCount(3);
    await page.getByRole('button', { name: 'Undo', exact: true }).click();
    await expect(page.locator('.figure-caption')).toBeHidden();
    await expect(compare(page)).toHaveCount(0);
    await expect(page.locator('svg[aria-label="Refinable function"] .phi-overlays path')).toHaveCount(0);
    expect((await lessons(page)).figure).toBeNull();
    await expect.poll(async () => (await hashParams(page)).has('fig')).toBe(false);
    await page.getByRole('button', { name: 'Redo', exact: true }).click();
    await expect(page.locator('.figure-caption')).toBeVisible();
    await expect(compare(page)).toHaveCount(3);
  });

  test('a repeated complaint is one notice, it goes when its cause does, and notices never push the editor down', async ({ page }) => {
    await openApp(page);
    const top = (await box(editor(page))).y;
    const field = page.getByRole('spinbutton', { name: 'h value', exact: true });
    for (const text of ['9', '7', '5']) {
      await field.fill(text);
      await field.press('Enter');
    }
    await expect(page.locator('.notice-warning')).toHaveCount(1);
    await expect(page.locator('.notice-warning')).toContainText('5 is too large');
    expect((await box(editor(page))).y).toBe(top);
    await field.fill('0.3');
    await field.press('Enter');
    await expect(page.locator('.notice-warning')).toHaveCount(0);
  });
});

test.describe('readable at a glance', () => {
  test('chart legends sit under the axes, and pins are distinct and labelled in every legend', async ({ page }) => {
    await openApp(page);
    await teaching(page).getByRole('button', { name: 'Pin', exact: true }).click();
    await setSlider(page, 'h', 0.25);
    await teaching(page).getByRole('button', { name: 'Pin', exact: true }).click();
    const pins = compare(page).and(page.locator('.overlay-pin'));
    await expect(pins).toHaveCount(2);
    const strokes = await pins.evaluateAll((paths) => paths.map((p) => getComputedStyle(p).stroke));
    expect(new Set(strokes).size).toBe(2);
    const legend = page.getByRole('list', { name: 'Editor legend' });
    await expect(legend).toContainText('Pin 1: Pitolli h = 0.5, N = 2, M = 3');
    await expect(legend).toContainText('Pin 2: Pitolli h = 0.25, N = 2, M = 3');
    for (const name of ['Refinable function', 'Mask coefficients']) {
      const chart = page.locator(`svg[aria-label="${name}"]`);
      await expect(chart.locator('.legend-label')).toContainText(['Pin 1: Pitolli h = 0.5, N = 2, M = 3', 'Pin 2: Pitolli h = 0.25, N = 2, M = 3']);
      const axis = await box(chart.locator('.x-axis'));
      for (const row of await chart.locator('.legend-row').all()) expect((await box(row)).y).toBeGreaterThanOrEqual(axis.y + axis.height - 1);
    }
  });

  test('the curvature comb is sized to the curve on the default design, and its Comb scale makes it longer', async ({ page }) => {
    await openApp(page);
    await page.getByRole('checkbox', { name: 'Curvature comb', exact: true }).check();
    const comb = editor(page).locator('path.comb-envelope');
    await expect(comb).toHaveAttribute('d', /^M/);
    const line = await box(curve(page));
    const teeth = await box(comb);
    expect(teeth.width).toBeLessThan(1.8 * line.width);
    expect(teeth.height).toBeLessThan(1.8 * line.height);
    // The whole comb stays inside the editor: no tooth runs off the drawing.
    const frame = await box(editor(page));
    const slack = 0.01 * Math.max(frame.width, frame.height);
    expect(teeth.x).toBeGreaterThanOrEqual(frame.x - slack);
    expect(teeth.y).toBeGreaterThanOrEqual(frame.y - slack);
    expect(teeth.x + teeth.width).toBeLessThanOrEqual(frame.x + frame.width + slack);
    expect(teeth.y + teeth.height).toBeLessThanOrEqual(frame.y + frame.height + slack);
    await page.getByRole('slider', { name: 'Comb scale', exact: true }).fill('2');
    await expect.poll(async () => (await box(comb)).width).toBeGreaterThan(teeth.width * 1.2);
  });

  test('every chart has axes: φ, the mask, S f, the B-basis, the cascade and κ(t)', async ({ page }) => {
    await openApp(page, '#family=gpp&m=3&h=4&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1');
    await page.getByRole('checkbox', { name: 'Function mode (S f)', exact: true }).check();
    await page.getByRole('checkbox', { name: 'Blending B-basis', exact: true }).check();
    await page.getByRole('checkbox', { name: 'Show cascade', exact: true }).check();
    await page.getByRole('checkbox', { name: 'Curvature comb', exact: true }).check();
    for (const name of ['Refinable function', 'Mask coefficients', 'Operator S f', 'B-basis', 'Cascade iterates', 'Curvature plot']) {
      const chart = page.locator(`svg[aria-label="${name}"]`);
      await expect(chart.locator('.x-axis .tick').first(), `${name} has an x axis`).toBeVisible();
      await expect(chart.locator('.y-axis .tick').first(), `${name} has a y axis`).toBeVisible();
    }
  });

  test('the B-basis functions of GPP Fig. 1 have seven distinct colours and the labels b₀ … b₆', async ({ page }) => {
    await openApp(page);
    await teaching(page).getByRole('button', { name: 'GPP Fig. 1', exact: true }).click();
    const chart = page.getByRole('img', { name: 'B-basis', exact: true });
    await expect(chart.locator('path.bb-basis')).toHaveCount(7);
    const strokes = await chart.locator('path.bb-basis').evaluateAll((paths) => paths.map((p) => getComputedStyle(p).stroke));
    expect(new Set(strokes).size).toBe(7);
    await expect(chart.locator('text.series-label')).toHaveText(['b₀', 'b₁', 'b₂', 'b₃', 'b₄', 'b₅', 'b₆']);
    await expect(page.getByRole('list', { name: 'B-basis checks' })).not.toContainText(/yes \(smallest value −/);
  });

  test('no mask formula is clipped, in any family', async ({ page }) => {
    for (const hash of ['#family=bspline&N=3&M=2', '#family=bspline&N=2&M=3', '#family=pitolli&h=0.5&N=2&M=3', '#family=gpp&m=3&h=4', '#family=gpp&m=5&h=6&l=2']) {
      await openApp(page, `${hash}&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1`);
      const clipped = await page.locator('.properties .formula').evaluateAll((boxes) => boxes.filter((b) => b.scrollWidth > b.clientWidth + 1).length);
      expect(clipped, `formulas clipped at ${hash}`).toBe(0);
    }
  });

  test('the speed readout shows beside the editor; each family keeps its parameters; sweep values are edited in the page', async ({ page }) => {
    await openApp(page);
    await page.getByRole('checkbox', { name: 'Show speed', exact: true }).check();
    const readout = page.locator('.editor-legend .readout');
    await expect(readout).toContainText(/compute .* ms · draw .* · .* curve points/);
    const editorBox = await box(page.getByRole('region', { name: 'Editor', exact: true }));
    const readoutBox = await box(readout);
    expect(readoutBox.y).toBeGreaterThanOrEqual(editorBox.y);
    expect(readoutBox.y + readoutBox.height).toBeLessThanOrEqual(editorBox.y + editorBox.height + 1);

    await setSlider(page, 'h', 0.3);
    await setSlider(page, 'N', 4);
    const scheme = page.getByRole('combobox', { name: 'Scheme', exact: true });
    await scheme.selectOption('bspline');
    await scheme.selectOption('pitolli');
    await expect(page.getByRole('slider', { name: 'h', exact: true })).toHaveValue('0.3');
    await expect(page.getByRole('slider', { name: 'N', exact: true })).toHaveValue('4');

    const values = page.getByRole('textbox', { name: 'Sweep values', exact: true });
    await values.fill('0.2, 0.4');
    await values.press('Enter');
    await expect.poll(async () => (await hashParams(page)).get('sweep')).toBe('0.2,0.4');
    await expect(compare(page)).toHaveCount(2);
    await values.fill('0.2, abc');
    await values.press('Enter');
    await expect(page.getByText("'abc' is not a number.", { exact: true })).toBeVisible();
    expect((await lessons(page)).sweep).toEqual([0.2, 0.4]);
  });

  test('a visible note says when h leaves the range the papers prove', async ({ page }) => {
    await openApp(page);
    const note = page.locator('.param-warning');
    await expect(note).toBeHidden();
    await setSlider(page, 'h', -0.5);
    await expect(note).toBeVisible();
    await expect(note).toContainText('Outside the proven range: h = −0.5 is outside [0, 1]');
    await setSlider(page, 'h', 0.5);
    await expect(note).toBeHidden();
  });
});

test('Export SVG of Fig. 4 holds its overlays, the legend, the parameters and the share link', async ({ page }) => {
  await openApp(page);
  await teaching(page).getByRole('button', { name: 'Pitolli Fig. 4', exact: true }).click();
  await expect(compare(page)).toHaveCount(4);
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Export SVG', exact: true }).click()]);
  const { readFile } = await import('node:fs/promises');
  const svg = await readFile((await download.path())!, 'utf8');
  // The h = 0.75 series is the live curve itself: one path, one legend entry.
  expect([...svg.matchAll(/<path class="overlay[^"]*" data-label="([^"]*)"/g)].map((m) => m[1])).toEqual(['h = 0.5', 'h = 0.25', 'h = 1 (B-spline b₂,₂)']);
  expect(svg.match(/<path class="curve"/g)).toHaveLength(1);
  for (const label of ['limit curve, h = 0.75, N = 2, M = 2 (also the h = 0.75 line)', 'control polygon', 'h = 0.25']) expect(svg).toContain(`>${label}</text>`);
  expect(svg).toContain('Pitolli Fig. 4 · Pitolli: h = 0.75, N = 2, M = 2');
  expect(svg).toMatch(/<dc:source>http[^<]*#family=pitolli&amp;h=0\.75&amp;N=2&amp;M=2[^<]*&amp;fig=pitolli-4<\/dc:source>/);
});
