import { test, expect } from './fixtures';
import { expectMask, hashParams, maskTitles, openApp, slider } from './app';
import { bsplineMask, gppMask, pitolliMask, type Mask } from '../../src/core/index';
import type { Page } from '@playwright/test';

const ALL = ['h', 'N', 'M', 'm', 'l'] as const;

const schemes: readonly { choice: string; family: string; sliders: readonly string[]; mask: (v: (name: string) => number) => Mask }[] = [
  { choice: 'bspline', family: 'bspline', sliders: ['N', 'M'], mask: (v) => bsplineMask(v('N'), v('M')) },
  { choice: 'gpp', family: 'gpp', sliders: ['m', 'h'], mask: (v) => gppMask(v('m'), v('h')) },
  { choice: 'gpp-l', family: 'gpp', sliders: ['m', 'h', 'l'], mask: (v) => gppMask(v('m'), v('h'), v('l')) },
  { choice: 'pitolli', family: 'pitolli', sliders: ['h', 'N', 'M'], mask: (v) => pitolliMask(v('h'), v('N'), v('M')) },
];

/** Reads every visible slider's value, so that the expected mask is built from what the page shows. */
async function sliderValues(page: Page, names: readonly string[]): Promise<(name: string) => number> {
  const values = new Map<string, number>();
  for (const name of names) values.set(name, Number(await slider(page, name).inputValue()));
  return (name) => values.get(name) ?? NaN;
}

test('switching the scheme shows exactly its sliders and draws its mask', async ({ page }) => {
  await openApp(page);
  const select = page.getByRole('combobox', { name: 'Scheme' });
  let previous = await maskTitles(page);

  for (const { choice, family, sliders, mask } of schemes) {
    await select.selectOption(choice);
    await expect(select).toHaveValue(choice);
    for (const name of ALL) {
      if (sliders.includes(name)) await expect(slider(page, name), `${choice} shows ${name}`).toBeVisible();
      else await expect(slider(page, name), `${choice} hides ${name}`).toBeHidden();
    }
    const expected = mask(await sliderValues(page, sliders));
    await expectMask(page, expected);
    const titles = await maskTitles(page);
    expect(titles, `the bars change for ${choice}`).not.toEqual(previous);
    previous = titles;
    await expect.poll(async () => (await hashParams(page)).get('family')).toBe(family);
  }
});
