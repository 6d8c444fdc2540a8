import { test, expect } from './fixtures';
import { hashParams, openApp } from './app';
import { FIGURES } from '../../src/state/figures';

/** A figure's button name in English, as the gallery shows it ("Pitolli Fig. 4", "GPP Fig. 1"). */
const figureName = (figure: { readonly paper: string; readonly number: number }): string => `${figure.paper === 'Pitolli' ? 'Pitolli' : 'GPP'} Fig. ${figure.number}`;

/** A caption as the page shows it: its _{…} and ^{…} marks become <sub> and <sup>, whose text is read without the marks. */
const shown = (caption: string): string => caption.replace(/[_^]\{([^{}]*)\}/g, '$1').replace(/[_^]([^\s{}])/g, '$1');

const teaching = (page: import('@playwright/test').Page) => page.getByRole('region', { name: 'Teaching', exact: true });

test('each figure opens from the gallery with its caption, its scheme and fig= in the link', async ({ page }) => {
  // Every figure in turn: on a busy machine this is longer than one check.
  test.slow();
  await openApp(page);
  for (const figure of FIGURES) {
    await teaching(page).getByRole('button', { name: figureName(figure), exact: true }).click();
    await expect(page.locator('.figure-caption')).toHaveText(shown(figure.caption));
    const expected = figure.parts[0]!.design.scheme;
    await expect.poll(() => page.evaluate(() => (window as unknown as { ripplet: { state(): { design: { scheme: unknown } } } }).ripplet.state().design.scheme)).toEqual(expected);
    await expect.poll(async () => (await hashParams(page)).get('fig')).toBe(figure.id);
  }
});

test('Fig. 4 draws its reference masks and φ with a legend, h = 0.75 once as the live one, and the live bars keep their titles', async ({ page }) => {
  await openApp(page);
  await teaching(page).getByRole('button', { name: 'Pitolli Fig. 4', exact: true }).click();
  const phi = page.locator('svg[aria-label="Refinable function"]');
  // The figure opens at h = 0.75, its solid series: that one is the live φ, drawn and named once.
  await expect(phi.locator('.phi-overlays path')).toHaveCount(3);
  await expect(phi.locator('.phi-overlays path.line-dashed')).toHaveCount(1);
  await expect(phi.locator('.phi-overlays path.line-dotted')).toHaveCount(1);
  await expect(phi.locator('.phi-overlays path.weight-thin')).toHaveCount(1);
  await expect(phi.locator('.legend-label')).toHaveText(['h = 0.75, N = 2, M = 2', 'h = 0.5', 'h = 0.25', 'h = 1 (B-spline b₂,₂)']);
  const mask = page.locator('svg[aria-label="Mask coefficients"]');
  await expect(mask.locator('.mask-reference')).toHaveCount(3);
  await expect(mask.locator('rect > title')).toHaveText(['a0 = 0.1875', 'a1 = 0.8125', 'a2 = 0.8125', 'a3 = 0.1875']);
  await expect(page.locator('svg[aria-label="Curve editor"] g[data-layer="compare"] path')).toHaveCount(3);
  await expect(page.locator('.editor-legend-list li')).toContainText(['limit curve, h = 0.75', 'control polygon', 'h = 0.5', 'h = 0.25', 'h = 1 (B-spline b₂,₂)']);
  await expect(page.locator('.editor-legend-list li')).toHaveCount(5);
});

test('a figure link opened in a fresh page restores the figure, its part and its overlays', async ({ page, context }) => {
  await openApp(page);
  await teaching(page).getByRole('button', { name: 'Pitolli Fig. 6', exact: true }).click();
  // The open figure's parts stand with its caption, next to the drawing, not in the Teaching region.
  await page.getByRole('button', { name: 'Right', exact: true }).click();
  await expect.poll(async () => (await hashParams(page)).get('fig')).toBe('pitolli-6/right');
  const hash = await page.evaluate(() => location.hash);

  const fresh = await context.newPage();
  await openApp(fresh, hash);
  await expect(fresh.locator('.figure-caption')).toHaveText(shown(FIGURES[5]!.caption));
  await expect(fresh.getByRole('button', { name: 'Right', exact: true })).toHaveAttribute('aria-pressed', 'true');
  await expect(fresh.locator('svg[aria-label="Curve editor"] g[data-layer="compare"] path')).toHaveCount(3);
  await fresh.close();
});

test('iterations step through the levels of Chaikin’s algorithm, doubling the points each time', async ({ page }) => {
  await openApp(page);
  await teaching(page).getByRole('button', { name: 'Pitolli Fig. 2', exact: true }).click();
  const readout = page.locator('.iteration-readout');
  // The caption's three iterations, all drawn at once.
  await expect(readout).toContainText('Level 3 of 3: 40 points');
  await expect(teaching(page).getByRole('button', { name: 'Next level', exact: true })).toBeDisabled();
  await teaching(page).getByRole('button', { name: 'Previous level', exact: true }).click();
  await expect(readout).toContainText('Level 2 of 3: 20 points');
  await teaching(page).getByRole('button', { name: 'Previous level', exact: true }).click();
  await expect(readout).toContainText('Level 1 of 3: 10 points');
  await teaching(page).getByRole('button', { name: 'Next level', exact: true }).click();
  await teaching(page).getByRole('button', { name: 'Next level', exact: true }).click();
  await expect(readout).toContainText('Level 3 of 3: 40 points');
  const path = page.locator('svg[aria-label="Curve editor"] g[data-layer="iterations"] path.iteration-line:not(.iteration-earlier)');
  await expect.poll(async () => ((await path.getAttribute('d')) ?? '').split('L').length).toBe(40);
  for (let k = 0; k < 3; k++) await teaching(page).getByRole('button', { name: 'Previous level', exact: true }).click();
  await expect(readout).toContainText('Level 0 of 3: the control polygon');
  await teaching(page).getByRole('button', { name: 'Play', exact: true }).click();
  await expect(readout).toContainText('Level 1 of 3', { timeout: 3000 });
  await teaching(page).getByRole('button', { name: 'Pause', exact: true }).click();
  await expect(teaching(page).getByRole('button', { name: 'Play', exact: true })).toBeVisible();
});

test('a pin stays while h changes, a sweep of h overlays four curves, and both clear', async ({ page }) => {
  await openApp(page);
  const layer = page.locator('svg[aria-label="Curve editor"] g[data-layer="compare"] path');
  await teaching(page).getByRole('button', { name: 'Pin', exact: true }).click();
  await expect(layer).toHaveCount(1);
  await page.getByRole('slider', { name: 'h', exact: true }).fill('0.25');
  await expect(layer).toHaveCount(1);
  await expect(page.locator('svg[aria-label="Refinable function"] .phi-overlays path.overlay-pin')).toHaveCount(1);
  await teaching(page).getByRole('button', { name: 'Sweep h', exact: true }).click();
  // The pin, and the sweep's h = 0.75, 0.5 and 1: its h = 0.25 is the live curve, drawn once.
  await expect(layer).toHaveCount(4);
  await expect.poll(async () => (await hashParams(page)).get('sweep')).toBe('0.75,0.5,0.25,1');
  await teaching(page).getByRole('button', { name: 'Clear pins', exact: true }).click();
  await expect(layer).toHaveCount(3);
  await teaching(page).getByRole('button', { name: 'Sweep h', exact: true }).click();
  await expect(layer).toHaveCount(0);
  await expect.poll(async () => (await hashParams(page)).has('sweep')).toBe(false);
});

test('the cascade view says the box at h = 0 converges in L¹ but not uniformly', async ({ page }) => {
  await openApp(page, '#family=pitolli&h=0&N=2&M=2&closed=1');
  await teaching(page).getByRole('checkbox', { name: 'Show cascade', exact: true }).check();
  await expect(page.locator('.cascade-message')).toContainText('converges in L¹');
  await expect(page.locator('.cascade-message')).toContainText('not uniformly');
  await expect(page.locator('.cascade-table tbody tr')).not.toHaveCount(0);
  await expect(page.locator('.cascade-table tbody tr td:nth-child(2)').first()).toHaveText('1.00');
  await page.getByRole('slider', { name: 'h', exact: true }).fill('1');
  await expect(page.locator('.cascade-message')).toContainText('converge uniformly');
});
