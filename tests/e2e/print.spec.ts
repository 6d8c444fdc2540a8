import { test, expect } from './fixtures';
import { openApp } from './app';

test('printing gives one clean page: the editor and the charts, with no controls', async ({ page }) => {
  await openApp(page);
  await expect(page.locator('svg[aria-label="Mask coefficients"] rect').first()).toBeAttached();
  await page.emulateMedia({ media: 'print' });
  for (const name of ['Curve editor', 'Refinable function', 'Mask coefficients']) {
    await expect(page.getByRole(name === 'Curve editor' ? 'group' : 'img', { name, exact: true }).first()).toBeVisible();
  }
  await expect(page.getByRole('toolbar')).toBeHidden();
  await expect(page.getByRole('region', { name: 'Controls' })).toBeHidden();
  await expect(page.getByRole('region', { name: 'Teaching' })).toBeHidden();
  await expect(page.getByRole('slider')).toHaveCount(0);
  // No button, field or select is printed; the control points stay, as dots of the drawing.
  await expect(page.locator('button:visible, input:visible, select:visible')).toHaveCount(0);
  // The drawing is printed whole: the curve lies inside the printed editor.
  const editor = (await page.locator('svg[aria-label="Curve editor"]').boundingBox())!;
  const curve = (await page.locator('svg[aria-label="Curve editor"] path.curve').boundingBox())!;
  expect(curve.x).toBeGreaterThanOrEqual(editor.x - 1);
  expect(curve.y).toBeGreaterThanOrEqual(editor.y - 1);
  expect(curve.x + curve.width).toBeLessThanOrEqual(editor.x + editor.width + 1);
  expect(curve.y + curve.height).toBeLessThanOrEqual(editor.y + editor.height + 1);

  for (const format of ['A4', 'Letter'] as const) {
    const pdf = await page.pdf({ format });
    const pages = pdf.toString('latin1').match(/\/Type\s*\/Page\b/g) ?? [];
    expect(pages, `one ${format} page`).toHaveLength(1);
  }
});

test('a page in dark mode prints in the light palette', async ({ page }) => {
  await page.emulateMedia({ colorScheme: 'dark' });
  await openApp(page);
  const paper = () => page.evaluate(() => getComputedStyle(document.body).backgroundColor);
  expect(await paper()).not.toBe('rgb(255, 255, 255)');
  await page.emulateMedia({ colorScheme: 'dark', media: 'print' });
  expect(await paper()).toBe('rgb(255, 255, 255)');
});
