import { test, expect } from './fixtures';
import { expectMask, maskTitles, openApp, setSlider, slider, titlesOf } from './app';
import { bsplineMask, gppMask, pitolliMask, type Mask } from '../../src/core/index';
import type { Page } from '@playwright/test';

type Choice = 'bspline' | 'pitolli' | 'gpp' | 'gpp-l';

/** The value every slider of the current scheme shows. */
async function values(page: Page, names: readonly string[]): Promise<Record<string, number>> {
  const entries = await Promise.all(names.map(async (name) => [name, Number(await slider(page, name).inputValue())] as const));
  return Object.fromEntries(entries);
}

const cases: readonly { choice: Choice; name: string; value: number; sliders: readonly string[]; mask: (v: Record<string, number>) => Mask }[] = [
  { choice: 'pitolli', name: 'h', value: 0.25, sliders: ['h', 'N', 'M'], mask: (v) => pitolliMask(v.h!, v.N!, v.M!) },
  { choice: 'pitolli', name: 'N', value: 4, sliders: ['h', 'N', 'M'], mask: (v) => pitolliMask(v.h!, v.N!, v.M!) },
  { choice: 'pitolli', name: 'M', value: 2, sliders: ['h', 'N', 'M'], mask: (v) => pitolliMask(v.h!, v.N!, v.M!) },
  { choice: 'bspline', name: 'N', value: 3, sliders: ['N', 'M'], mask: (v) => bsplineMask(v.N!, v.M!) },
  { choice: 'bspline', name: 'M', value: 4, sliders: ['N', 'M'], mask: (v) => bsplineMask(v.N!, v.M!) },
  { choice: 'gpp', name: 'm', value: 4, sliders: ['m', 'h'], mask: (v) => gppMask(v.m!, v.h!) },
  { choice: 'gpp', name: 'h', value: 4, sliders: ['m', 'h'], mask: (v) => gppMask(v.m!, v.h!) },
  { choice: 'gpp-l', name: 'l', value: 1, sliders: ['m', 'h', 'l'], mask: (v) => gppMask(v.m!, v.h!, v.l!) },
];

for (const { choice, name, value, sliders, mask } of cases) {
  test(`the ${choice} slider ${name} sets the mask bars to exactly the core's coefficients`, async ({ page }) => {
    await openApp(page);
    if (choice !== 'pitolli') await page.getByRole('combobox', { name: 'Scheme' }).selectOption(choice);
    // Every slider of the new family, not just one named like the old family's (Pitolli has an h too).
    for (const each of sliders) await expect(slider(page, each)).toBeVisible();
    await expect.poll(() => page.evaluate(() => (window as unknown as { ripplet: { state(): { design: { scheme: { family: string } } } } }).ripplet.state().design.scheme.family)).toBe(choice === 'gpp-l' ? 'gpp' : choice);
    await expectMask(page, mask(await values(page, sliders)));
    const before = await maskTitles(page);

    const taken = await setSlider(page, name, value);
    expect(taken, `slider ${name} takes the value ${value}`).toBeCloseTo(value, 9);
    const now = await values(page, sliders);
    await expectMask(page, mask(now));
    expect(titlesOf(mask(now))).not.toEqual(before);
  });
}

// Math.pow differs in the last bit between Node's and Chromium's V8 (2 ** -2.5 is …687 in Node 20, …69 in
// Chromium 156); the masks' powers of two go through core/masks/exp2.ts, so fractional exponents match exactly.
test("fractional GPP exponents draw exactly the core's coefficients, as computed in Node", async ({ page }) => {
  await openApp(page);
  await page.getByRole('combobox', { name: 'Scheme' }).selectOption('gpp-l');
  expect(await setSlider(page, 'l', 1.5)).toBe(1.5);
  expect(await setSlider(page, 'h', 4.37)).toBe(4.37);
  const m = Number(await slider(page, 'm').inputValue());
  await expectMask(page, gppMask(m, 4.37, 1.5));
});
