import { test, expect } from './fixtures';
import { openApp, setSlider } from './app';
import type { Page } from '@playwright/test';

const panel = (page: Page) => page.getByRole('region', { name: 'Properties', exact: true });
const instanceFormula = (page: Page) => panel(page).locator('[data-formula="instance"] math');
const rootDots = (page: Page) => page.locator('svg[aria-label="Roots of q(z)"] circle.root');

/** How many roots q should have by the frame's own numbers: K − (M − 1)·factors, and how many dots are drawn. */
async function rootCounts(page: Page): Promise<{ expected: number; drawn: number } | null> {
  return page.evaluate(() => {
    const ripplet = (window as unknown as { ripplet: { frame(): { mask: Float64Array; dilation: number; info: { factors: number } } | null } }).ripplet;
    const frame = ripplet.frame();
    if (!frame) return null;
    const expected = frame.mask.length - 1 - (frame.dilation - 1) * frame.info.factors;
    const drawn = document.querySelectorAll('svg[aria-label="Roots of q(z)"] circle.root').length;
    return { expected, drawn };
  });
}

test('the mask formula is MathML with the current h, N, M, and it follows the h slider', async ({ page }) => {
  await openApp(page);
  await expect(panel(page).locator('.formula-name')).toHaveText('Pitolli (25)');
  await expect(instanceFormula(page)).toHaveText('ak=0.5·bk,2,3+0.5·bk−1,1,3');
  const namespace = await instanceFormula(page).evaluate((math) => math.namespaceURI);
  expect(namespace).toBe('http://www.w3.org/1998/Math/MathML');
  const box = await instanceFormula(page).boundingBox();
  expect(box?.width ?? 0, 'the browser lays the MathML out').toBeGreaterThan(50);

  expect(await setSlider(page, 'h', 0.25)).toBe(0.25);
  await expect(instanceFormula(page)).toHaveText('ak=0.25·bk,2,3+0.75·bk−1,1,3');
  expect(await setSlider(page, 'h', 1)).toBe(1);
  await expect(instanceFormula(page)).toHaveText('ak=bk,2,3');
  await expect(panel(page).locator('[style]')).toHaveCount(0);
});

test('the roots plot shows K − (M − 1)·factors roots of q, each titled with its value', async ({ page }) => {
  await openApp(page);
  // Pitolli h = 0.5, N = 2, M = 3: q ∝ 1 + 4z + z², roots −2 ± √3 (K = 6, two factors).
  await expect(rootDots(page)).toHaveCount(2);
  await expect.poll(() => rootCounts(page)).toEqual({ expected: 2, drawn: 2 });
  const titles = await rootDots(page).locator('title').allTextContents();
  expect(titles.sort()).toEqual(['z = −0.2679', 'z = −3.732']);
  await expect(panel(page).locator('[data-formula="factorisation"] math').first()).toHaveText('p(z)=(1+z+z2)2·q(z)');

  // N = 4, M = 2: K = 5 and N + M − 3 = 3 factors (1 + z) leave two roots.
  await setSlider(page, 'M', 2);
  await setSlider(page, 'N', 4);
  await expect.poll(() => rootCounts(page)).toEqual({ expected: 2, drawn: 2 });

  // A B-spline symbol is all factors: q is a constant with no roots.
  await page.getByRole('combobox', { name: 'Scheme', exact: true }).selectOption('bspline');
  await expect.poll(() => rootCounts(page)).toEqual({ expected: 0, drawn: 0 });
  await expect(panel(page).locator('.roots-caption')).toHaveText('q is a constant: no finite roots.');

  await page.getByRole('combobox', { name: 'Scheme', exact: true }).selectOption('gpp-l');
  await expect(panel(page).locator('.formula-name')).toHaveText('GPP (20)');
  // l ≠ 2 keeps (19)'s quartic whole: K = m + 1 and m − 3 factors leave four roots.
  expect(await setSlider(page, 'l', 1)).toBe(1);
  await expect.poll(() => rootCounts(page)).toEqual({ expected: 4, drawn: 4 });
});

test('for h = 1.5, M = 3 the panel says why total positivity is not proven, and that q is not Hurwitz', async ({ page }) => {
  await openApp(page);
  expect(await setSlider(page, 'h', 1.5)).toBe(1.5);
  const tp = panel(page).locator('[data-property="tp"] dd');
  await expect(tp).toHaveText('not proven: h = 1.5 is outside [0, 1], the range the first paper proves for M = 3.');
  // q ∝ 1.5 + 1.5z²: roots ±i on the imaginary axis.
  await expect(panel(page).locator('.roots-caption')).toHaveText('2 roots: 2 with Re z ≥ 0, so q is not Hurwitz.');
  await expect(instanceFormula(page)).toHaveText('ak=1.5·bk,2,3−0.5·bk−1,1,3');
});

test('the shape row says why S f preserves shape or not, and the twin row names the other family', async ({ page }) => {
  await openApp(page);
  const shape = panel(page).locator('[data-property="shape"] dd');
  await expect(shape).toContainText('S f: proven: 0 ≤ h = 0.5 ≤ 1');
  await expect(shape).toContainText('with r = 2 ≥ 2 factors, so S f keeps monotonicity and convexity (Pitolli §1, (5)–(6) and (28))');
  await setSlider(page, 'M', 2);
  await expect(shape).toContainText('S f: not proven: S f reproduces only constants: r = 1 < 2 factors');
  await expect(panel(page).locator('[data-property="twin"] dd')).toContainText('GPP (m, h) with m = 2, h = 3');
  await page.getByRole('combobox', { name: 'Scheme', exact: true }).selectOption('gpp');
  await expect(panel(page).locator('.formula-name')).toHaveText('GPP (16)');
  await expect(panel(page).locator('[data-property="twin"] dd')).toContainText('Pitolli h =');
});
