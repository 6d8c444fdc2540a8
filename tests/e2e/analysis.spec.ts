import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { openApp } from './app';

const POLYGON = 'closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1';

async function openFunctionMode(page: Page, hash: string): Promise<void> {
  await openApp(page, hash);
  await page.getByRole('checkbox', { name: 'Function mode (S f)', exact: true }).check();
}

/** Opens the app at `hash` with the B-basis panel open on [α, β], and returns the list of its checks. */
async function openBBasis(page: Page, hash: string, alpha: number, beta: number) {
  await openApp(page, hash);
  await page.getByRole('checkbox', { name: 'Blending B-basis', exact: true }).check();
  await page.getByRole('spinbutton', { name: 'α', exact: true }).fill(String(alpha));
  await page.getByRole('spinbutton', { name: 'β', exact: true }).fill(String(beta));
  await page.getByRole('spinbutton', { name: 'β', exact: true }).press('Enter');
  return page.getByRole('list', { name: 'B-basis checks', exact: true });
}

function operatorChart(page: Page) {
  return page.getByRole('img', { name: 'Operator S f', exact: true });
}

/** The sign-change cells of the table's row named `row`. */
async function counts(page: Page, row: string): Promise<string[]> {
  return page.getByRole('table', { name: 'Sign changes', exact: true }).getByRole('row', { name: row }).getByRole('cell').allTextContents();
}

test('typing f(x) draws S f, f and the samples, and counts the sign changes', async ({ page }) => {
  await openFunctionMode(page, '#family=pitolli&h=0.5&N=2&M=3&' + POLYGON);
  await page.getByRole('textbox', { name: 'f(x)', exact: true }).fill('abs(x)');
  await expect(page.getByRole('combobox', { name: 'Test function', exact: true })).toHaveValue('own');
  const chart = operatorChart(page);
  await expect(chart.locator('path.sf-operator')).toHaveCount(1);
  await expect(chart.locator('path.sf-operator')).toHaveAttribute('d', /^M/);
  await expect(chart.locator('path.sf-f')).toHaveAttribute('d', /^M/);
  // On [−5, 5] with L = 3 the nodes ξ_k = k + 3/2 are the ten half-integers −4.5 … 4.5.
  await expect(chart.locator('circle.sf-sample')).toHaveCount(10);
  // |x| turns once and is convex; the shape-preserving S_{0.5,2,3} keeps both, and a theorem says it always does.
  await expect.poll(() => counts(page, 'Pitolli h = 0.5, N = 2, M = 3')).toEqual(['1 → 1', '0 → 0']);
  await expect(page.getByRole('list', { name: 'Shape verdict' })).toContainText('Pitolli h = 0.5, N = 2, M = 3: shape proven: 0 ≤ h = 0.5 ≤ 1');
});

test('Fig. 7: S_{h,2,2} f of (10) changes convexity more often than its samples, and the panel says it is not shape preserving', async ({ page }) => {
  await openFunctionMode(page, '#family=pitolli&h=0.5&N=2&M=2&' + POLYGON);
  await page.getByRole('combobox', { name: 'Test function', exact: true }).selectOption('paper10');
  // The samples turn once (Δ) and change convexity twice (Δ²); S f changes it at more places on every finer grid,
  // which is no count of S f's, so none is printed.
  await expect.poll(() => counts(page, 'Pitolli h = 0.5, N = 2, M = 2')).toEqual(['1 → 1', '2 → more on every finer grid']);
  const verdict = page.getByRole('list', { name: 'Shape verdict' });
  await expect(verdict).toContainText('shape lost here: S f loses the convexity of the samples of f = (10)');
  await expect(verdict).not.toContainText('218');
  await expect(operatorChart(page).locator('rect.lost-band')).not.toHaveCount(0);
  await expect(page.getByRole('region', { name: 'Properties', exact: true }).locator('[data-property="shape"] dd')).toContainText('S f: lost here');
});

test('at h = −0.5, N = 2, M = 3 neither panel says shape preserving: the monotone ramp is lost, the square’s curve is not convex', async ({ page }) => {
  await openFunctionMode(page, '#family=pitolli&h=-0.5&N=2&M=3&closed=1&pts=0,0;1,0;1,1;0,1');
  await page.getByRole('combobox', { name: 'Test function', exact: true }).selectOption('ramp');
  await expect.poll(() => counts(page, 'Pitolli h = −0.5, N = 2, M = 3')).toEqual(['0 → more on every finer grid', '1 → more on every finer grid']);
  const verdict = page.getByRole('list', { name: 'Shape verdict' });
  await expect(verdict).toContainText('shape lost here: S f loses the monotonicity of the samples of f = monotone ramp near [');
  await expect(verdict).not.toContainText('keeps monotonicity and convexity');
  const properties = page.getByRole('region', { name: 'Properties', exact: true });
  await expect(properties.locator('[data-property="shape"] dd')).toContainText('S f: lost here');
  await expect(properties.locator('[data-property="curve-shape"] dd')).toContainText('lost here: the polygon is convex but the curve is not');
  await expect(page.locator('.shape-verdict')).toContainText('Lost here: the polygon is convex but the curve is not');
  await expect(page.locator('.shape-verdict')).not.toContainText('gives a convex curve;');
  await expect(page.locator('svg[aria-label="Curve editor"] path.lost-marks')).toHaveAttribute('d', /^M/);
  await expect(page.getByRole('list', { name: 'Editor legend' })).toContainText('convexity lost here');
});

test('a bad expression shows the parser\'s message and keeps the text', async ({ page }) => {
  await openFunctionMode(page, '');
  const field = page.getByRole('textbox', { name: 'f(x)', exact: true });
  await field.fill('sin(x))');
  await expect(page.getByText("f(x): unexpected ')' at column 7", { exact: true })).toBeVisible();
  await expect(field).toHaveAttribute('aria-invalid', 'true');
  await expect(field).toHaveValue('sin(x))');
  await field.fill('foo(x)');
  await expect(page.getByText("f(x): unknown function 'foo' at column 1", { exact: true })).toBeVisible();
  await field.fill('sin(x)');
  await expect(field).toHaveAttribute('aria-invalid', 'false');
  await expect(operatorChart(page).locator('path.sf-operator')).toHaveAttribute('d', /^M/);
});

test('the interval [a, b] can be set, and a < b is required', async ({ page }) => {
  await openFunctionMode(page, '#family=bspline&N=2&M=2&' + POLYGON);
  await page.getByRole('textbox', { name: 'f(x)', exact: true }).fill('x');
  await page.getByRole('spinbutton', { name: 'a', exact: true }).fill('-2');
  await page.getByRole('spinbutton', { name: 'b', exact: true }).fill('2');
  await page.getByRole('spinbutton', { name: 'b', exact: true }).press('Enter');
  await expect.poll(() => page.evaluate(() => (window as unknown as { ripplet: { state(): { teach: { analysis: { interval: number[] } } } } }).ripplet.state().teach.analysis.interval)).toEqual([-2, 2]);
  // ξ_k = k + 3/2 in [−2, 2]: −1.5, −0.5, 0.5, 1.5.
  await expect(operatorChart(page).locator('circle.sf-sample')).toHaveCount(4);
  await page.getByRole('spinbutton', { name: 'a', exact: true }).fill('3');
  await page.getByRole('spinbutton', { name: 'a', exact: true }).press('Enter');
  await expect(page.getByText('a must be less than b (got a = 3, b = 2).', { exact: true })).toBeVisible();
});

test('the B-basis of gppMask(3, 4) on [0, 4] has n = 7 functions and satisfies Proposition A', async ({ page }) => {
  const checks = await openBBasis(page, '#family=gpp&m=3&h=4&' + POLYGON, 0, 4);
  const chart = page.getByRole('img', { name: 'B-basis', exact: true });
  await expect(chart.locator('path.bb-basis')).toHaveCount(7);
  await expect(chart.locator('path.bb-shifted')).toHaveCount(7);
  await expect(checks).toContainText('n = 7 functions: n = β − α + L − 1 = 4 − 0 + 4 − 1.');
  await expect(checks).toContainText('Partition of unity Σ b_i = 1: holds');
  await expect(checks).toContainText('End-point interpolation (only b₀ is nonzero at α, only b₆ at β): holds');
  await expect(checks).toContainText('exact end limits): holds.');
});

test('for the B-spline of degree 12 on [0, 32] the B-basis panel says Proposition A holds', async ({ page }) => {
  const checks = await openBBasis(page, '#family=bspline&N=12&M=2&' + POLYGON, 0, 32);
  await expect(checks).toContainText('n = 44 functions: n = β − α + L − 1 = 32 − 0 + 13 − 1.');
  await expect(checks).toContainText('exact end limits): holds.');
  await expect(checks).not.toContainText('fails');
  await page.screenshot({ path: test.info().outputPath('bbasis-bspline12.png'), fullPage: true });
});

test('the B-basis panel reports the core\'s refusal for a mask with a_0 = 0 (h = 0)', async ({ page }) => {
  await openApp(page, '#family=pitolli&h=0&N=2&M=3&' + POLYGON);
  await page.getByRole('checkbox', { name: 'Blending B-basis', exact: true }).check();
  await expect(page.getByText(/^The B-basis cannot be built: mask end coefficients a_0 and a_K must be nonzero/)).toBeVisible();
  await expect(page.getByRole('img', { name: 'B-basis', exact: true }).locator('path.bb-basis')).toHaveCount(0);
});
