import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { curve, expectMask, hashParams, maskTitles, openApp, settled } from './app';
import { customMask, pitolliMask } from '../../src/core/index';

const FOUR_POINT = '#family=custom&M=2&a=-1/16,0,9/16,1,9/16,0,-1/16&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1';
const coefficients = (page: Page) => page.getByRole('textbox', { name: 'Coefficients' });
const panel = (page: Page) => page.getByRole('region', { name: 'Properties', exact: true });
const bar = (page: Page, k: number) => page.locator(`svg[aria-label="Mask coefficients"] g.mask-coefficient[data-index="${k}"]`);

/** The phase sums of the link's coefficients a, dilation M: each must be 1. */
async function linkPhaseSums(page: Page): Promise<number[]> {
  const params = await hashParams(page);
  const M = Number(params.get('M'));
  const a = (params.get('a') ?? '').split(',').map((t) => (t.includes('/') ? Number(t.split('/')[0]) / Number(t.split('/')[1]) : Number(t)));
  return Array.from({ length: M }, (_, r) => a.filter((_, k) => k % M === r).reduce((s, v) => s + v, 0));
}

test('Custom mask in the Scheme selector starts from the current family’s mask, and the link carries it', async ({ page }) => {
  await openApp(page);
  await page.getByRole('combobox', { name: 'Scheme' }).selectOption({ label: 'Custom mask' });
  // The default Pitolli h = 1/2, N = 2, M = 3 mask (25), as fractions: a_k = (b_(k,2,3) + b_(k−1,1,3))/2.
  await expect(coefficients(page)).toHaveValue('1/18, 1/3, 2/3, 8/9, 2/3, 1/3, 1/18');
  await expectMask(page, pitolliMask(0.5, 2, 3));
  await expect.poll(async () => (await hashParams(page)).get('family')).toBe('custom');
  expect((await hashParams(page)).get('a')).toBe('1/18,1/3,2/3,8/9,2/3,1/3,1/18');
  await expect(curve(page)).toHaveAttribute('d', /^M/);
});

test('typed coefficients with fractions become the mask, φ and the curve; the properties panel reads them', async ({ page }) => {
  await openApp(page, FOUR_POINT.replace('a=-1/16,0,9/16,1,9/16,0,-1/16', 'a=1/4,3/4,3/4,1/4'));
  await coefficients(page).fill('-1/16, 0, 9/16, 1, 9/16, 0, −1/16');
  await coefficients(page).press('Enter');
  await expectMask(page, customMask([-1 / 16, 0, 9 / 16, 1, 9 / 16, 0, -1 / 16], 2));
  await expect.poll(async () => (await hashParams(page)).get('a')).toBe('-1/16,0,9/16,1,9/16,0,-1/16');
  await expect(panel(page)).toContainText('φ is C¹');
  await expect(panel(page)).toContainText('not C²');
  await expect(panel(page)).toContainText('[0, 6]');
  await expect(panel(page)).toContainText('no theorem covers this mask');
  await expect(curve(page)).toHaveAttribute('d', /^M/);
});

test('a mask that breaks the sum rule is refused beside the box, with its phase sums, and nothing changes', async ({ page }) => {
  await openApp(page, FOUR_POINT);
  const before = await maskTitles(page);
  await coefficients(page).fill('1/2, 1/2, 1/2, 1/4');
  await coefficients(page).press('Enter');
  const error = page.locator('.custom-coefficients .field-error');
  await expect(error).toContainText('sum rule');
  await expect(error).toContainText('a_0 + a_2 = 1, a_1 + a_3 = 0.75');
  await expect(coefficients(page)).toHaveAttribute('aria-invalid', 'true');
  expect(await maskTitles(page)).toEqual(before);
  await coefficients(page).fill('1/2, 9/0');
  await coefficients(page).press('Enter');
  await expect(error).toContainText("a_1 = '9/0': divides by zero");
});

test('the link family=custom&M=2&a=… opens the 4-point scheme, and the presets load theirs', async ({ page }) => {
  await openApp(page, FOUR_POINT);
  await expect(coefficients(page)).toHaveValue('-1/16, 0, 9/16, 1, 9/16, 0, -1/16');
  const presets = page.getByRole('combobox', { name: 'Presets' });
  await presets.selectOption({ label: 'Daubechies D4, scaled to the sum rule' });
  const s3 = Math.sqrt(3);
  await expectMask(page, customMask([1 + s3, 3 + s3, 3 - s3, 1 - s3].map((v) => v / 4), 2));
  await expect(panel(page)).toContainText('φ is C⁰');
  await presets.selectOption({ label: 'Ternary interpolatory 4-point scheme (cubic precision)' });
  await expectMask(page, customMask([-4, -5, 0, 30, 60, 81, 60, 30, 0, -5, -4].map((v) => v / 81), 3));
  await expect.poll(async () => (await hashParams(page)).get('M')).toBe('3');
  await expect(coefficients(page)).toHaveValue('-4/81, -5/81, 0, 10/27, 20/27, 1, 20/27, 10/27, 0, -5/81, -4/81');
  await presets.selectOption({ label: '4-point scheme (Dyn–Levin–Gregory, w = 1/16)' });
  await expect(coefficients(page)).toHaveValue('-1/16, 0, 9/16, 1, 9/16, 0, -1/16');
});

test('dragging a bar changes a_k, keeps the sum rule and the symmetry, and is one undo step', async ({ page }) => {
  await openApp(page, FOUR_POINT);
  // The bars stand still once the chart's card is whole: its Listen buttons come in a chunk of their own.
  await expect(page.locator('.mask-chart .nonvisual-panel')).toBeAttached();
  await settled(page);
  const target = bar(page, 2).locator('rect');
  const box = (await target.boundingBox())!;
  await page.mouse.move(box.x + box.width / 2, box.y + 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2, box.y - 30, { steps: 6 });
  await page.mouse.up();
  await expect.poll(async () => (await hashParams(page)).get('a')).not.toBe('-1/16,0,9/16,1,9/16,0,-1/16');
  for (const s of await linkPhaseSums(page)) expect(s).toBeCloseTo(1, 12);
  const a = ((await hashParams(page)).get('a') ?? '').split(',');
  expect(a[2]).toBe(a[4]);
  expect(a[0]).toBe(a[6]);
  expect(Number(eval0(a[2]!))).toBeGreaterThan(9 / 16);
  await page.getByRole('button', { name: 'Undo' }).click();
  await expect.poll(async () => (await hashParams(page)).get('a')).toBe('-1/16,0,9/16,1,9/16,0,-1/16');

  // From the keyboard: a focused bar moves by 1/64.
  await bar(page, 2).focus();
  await page.keyboard.press('ArrowUp');
  await expect.poll(async () => (await hashParams(page)).get('a')).toBe('-5/64,0,37/64,1,37/64,0,-5/64');
});

test('a mask without a limit shows its bars and diverging cascade, but no limit curve, and says why', async ({ page }) => {
  // pitolliMask(−0.3, 2, 2) typed in: φ is not bounded.
  await page.goto('./#family=custom&M=2&a=-3/40,43/40,43/40,-3/40&closed=1');
  await expect(page.getByText(/No limit curve is drawn for this mask/)).toBeVisible();
  await expect(page.getByText(/φ is not bounded/).first()).toBeVisible();
  await expect(curve(page)).toHaveAttribute('d', '');
  await expect(page.locator('svg[aria-label="Mask coefficients"] rect.mask-bar')).toHaveCount(4);
  await expect(page.getByText(/no φ: cascade, level \d+/)).toBeVisible();
  // Back to a convergent mask: the curve returns.
  await page.getByRole('combobox', { name: 'Presets' }).selectOption({ label: '4-point scheme (Dyn–Levin–Gregory, w = 1/16)' });
  await expect(curve(page)).toHaveAttribute('d', /^M/);
});

test('a ripplet/1 file exported from a custom mask carries it', async ({ page }) => {
  await openApp(page, FOUR_POINT);
  const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Export JSON' }).click()]);
  const text = await (await download.createReadStream()).toArray().then((chunks) => Buffer.concat(chunks).toString('utf8'));
  const file = JSON.parse(text) as { scheme: unknown; dilation: number };
  expect(file.scheme).toEqual({ family: 'custom', M: 2, a: [-1 / 16, 0, 9 / 16, 1, 9 / 16, 0, -1 / 16] });
  expect(file.dilation).toBe(2);
});

/** A coefficient as the link writes it, as a number. */
function eval0(text: string): number {
  return text.includes('/') ? Number(text.split('/')[0]) / Number(text.split('/')[1]) : Number(text);
}

test('the link keys family=custom, M and a round-trip: the address keeps them, and a reload opens the same mask', async ({ page }) => {
  await openApp(page, FOUR_POINT);
  const params = await hashParams(page);
  expect([params.get('family'), params.get('M'), params.get('a')]).toEqual(['custom', '2', '-1/16,0,9/16,1,9/16,0,-1/16']);
  const titles = await maskTitles(page);
  await page.reload();
  await expect(coefficients(page)).toHaveValue('-1/16, 0, 9/16, 1, 9/16, 0, -1/16');
  expect(await maskTitles(page)).toEqual(titles);
  await expect(curve(page)).toHaveAttribute('d', /^M/);
});

// The other refusals of a custom link are checked in tests/unit/state/startup.test.ts.
for (const { what, a, message } of [
  { what: 'breaks the sum rule', a: '1/2,1/2,1/2,1/4', message: /sum rule.*a_0 \+ a_2 = 1, a_1 \+ a_3 = 0\.75/ },
]) {
  test(`a custom link whose mask ${what} says why and draws the default design, quickly`, async ({ page }) => {
    const started = Date.now();
    await openApp(page, `#family=custom&M=2&a=${a}&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1`);
    await expect(page.getByRole('alert')).toContainText('The shared link was not opened');
    await expect(page.getByRole('alert')).toContainText(message);
    await expect(curve(page)).toHaveAttribute('d', /^M/);
    expect(Date.now() - started, 'the page did not freeze').toBeLessThan(10_000);
  });
}
