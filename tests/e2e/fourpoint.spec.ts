import { test, expect } from './fixtures';
import { curve, expectMask, hashParams, openApp, setSlider, slider } from './app';
import { customMask } from '../../src/core/index';

const panel = (page: import('@playwright/test').Page) => page.getByRole('region', { name: 'Properties', exact: true });
const fourPoint = (w: number) => customMask([-w, 0, 0.5 + w, 1, 0.5 + w, 0, -w], 2);

test('the four-point family: its w slider, its mask, its link and its C¹ range in Properties', async ({ page }) => {
  await openApp(page, '#family=fourpoint&w=0.0625');
  await expect(page.getByRole('combobox', { name: 'Scheme' })).toHaveValue('fourpoint');
  await expect(slider(page, 'w')).toHaveValue('0.0625');
  await expectMask(page, fourPoint(1 / 16));
  await expect(panel(page)).toContainText('φ is C¹');
  await expect(curve(page)).toHaveAttribute('d', /^M/);

  expect(await setSlider(page, 'w', 0.2)).toBeCloseTo(0.2, 12);
  await expect.poll(async () => (await hashParams(page)).get('w')).toBe('0.2');
  expect((await hashParams(page)).get('family')).toBe('fourpoint');
  await expectMask(page, fourPoint(0.2));
  await expect(panel(page)).toContainText('φ is C⁰');
  await expect(panel(page)).toContainText('not C¹');
});
