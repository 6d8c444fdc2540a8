import type { Locator, Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { openApp, slider } from './app';
import { nestedScrollBoxes } from './layoutChecks';
import { openEveryCard } from './targetChecks';

// Written out here, not read from the app: every action the toolbar offers, wide or narrow.
const TOOLBAR_ACTIONS = ['Undo', 'Redo', 'New', 'Export JSON', 'Export SVG', 'Export curve…', 'Export PNG', 'Import JSON', 'Copy link', 'Saved designs', 'Lessons', 'Present', 'Embed', 'Element', 'Compare'];

const SCREENS = [
  { width: 320, height: 640 },
  { width: 390, height: 844 },
  { width: 820, height: 1180 },
] as const;

/** Whether the element's whole box is inside the window, as the page stands (no scrolling). */
async function onScreen(locator: Locator): Promise<boolean> {
  return locator.evaluate((element) => {
    const r = element.getBoundingClientRect();
    return r.width > 0 && r.height > 0 && r.top >= 0 && r.left >= 0 && r.bottom <= innerHeight && r.right <= innerWidth;
  });
}

const toolbar = (page: Page) => page.getByRole('toolbar', { name: 'Toolbar' });
const more = (page: Page) => toolbar(page).getByRole('button', { name: 'More', exact: true });
const shownButtons = (page: Page) => toolbar(page).locator('button:visible');

for (const viewport of SCREENS) {
  test.describe(`at ${viewport.width} × ${viewport.height}, touch`, () => {
    test.use({ viewport, isMobile: true, hasTouch: true });

    // Two page loads for the five checks: the default design, read before the toolbar's menu is used, and Fig. 6.
    test('at load the drawing, the h slider and the hints are on screen, the toolbar is one row with More, and with Fig. 6 no card is a scroll box', async ({ page }) => {
      test.setTimeout(60_000);
      await test.step('at load the drawing and the h slider are on screen, and every hint points at something there', async () => {
        await openApp(page);
        expect(await page.evaluate(() => scrollY)).toBe(0);
        expect(await onScreen(page.locator('svg.editor-canvas')), 'the drawing is on the first screen').toBe(true);
        expect(await onScreen(slider(page, 'h')), 'the h slider is on the first screen').toBe(true);
        // What each hint names, and where it must be: on screen, or (for "below") further down the page.
        const hints = page.getByRole('list', { name: 'Hints' }).getByRole('listitem');
        await expect(hints.first()).toBeVisible();
        for (const hint of await hints.filter({ visible: true }).all()) {
          const text = (await hint.textContent()) ?? '';
          expect(await onScreen(hint), `the hint "${text}" is on screen`).toBe(true);
          if (text.includes('Drag a point')) expect(await onScreen(page.locator('svg[aria-label="Curve editor"] .handle').first())).toBe(true);
          else if (text.includes('Move h')) expect(await onScreen(slider(page, 'h'))).toBe(true);
          else if (text.includes('under Figures, below')) {
            const figures = page.getByRole('heading', { name: 'Figures' });
            expect((await figures.boundingBox())!.y).toBeGreaterThan((await hint.boundingBox())!.y);
          } else throw new Error(`a hint this test does not know: ${text}`);
        }
      });
      if (viewport.width === 390) {
        await test.step('the page is at most 3 screens tall: the less-used cards start closed, and each opens and closes', async () => {
          await expect(page.locator('svg[aria-label="Mask coefficients"] rect').first()).toBeAttached();
          await expect(page.locator('.properties dl')).toBeAttached();
          const height = () => page.evaluate(() => document.documentElement.scrollHeight);
          expect(await height()).toBeLessThanOrEqual(3 * 844);
          for (const name of ['Properties', 'Figures', 'Function and B-basis', 'Shape checks', 'Points', 'Video']) {
            // Named by its title alone: the chevron is drawn, not read.
            const toggle = page.getByRole('heading', { name, exact: true }).getByRole('button', { name, exact: true });
            await expect(toggle, `${name} starts closed`).toHaveAttribute('aria-expanded', 'false');
          }
          const properties = page.getByRole('region', { name: 'Properties', exact: true });
          await expect(properties.locator('dl')).toBeHidden();
          const closed = await height();
          await page.getByRole('button', { name: 'Properties', exact: true }).click();
          await expect(page.getByRole('button', { name: 'Properties', exact: true })).toHaveAttribute('aria-expanded', 'true');
          await expect(properties.locator('dl')).toBeVisible();
          expect(await height()).toBeGreaterThan(closed + 300);
          await page.getByRole('button', { name: 'Properties', exact: true }).click();
          await expect(properties.locator('dl')).toBeHidden();
        });
      }
      await test.step('the toolbar is one row, and More opens the rest of its actions, closes with Escape and gives focus back', async () => {
        const tops = await shownButtons(page).evaluateAll((buttons) => buttons.map((button) => Math.round(button.getBoundingClientRect().top)));
        expect(new Set(tops).size, 'every shown button on one row').toBe(1);
        await expect(more(page)).toHaveAttribute('aria-expanded', 'false');
        const row = await shownButtons(page).allTextContents();
        await more(page).click();
        await expect(more(page)).toHaveAttribute('aria-expanded', 'true');
        const all = (await shownButtons(page).allTextContents()).map((text) => text.trim()).filter((text) => text !== 'More');
        expect([...all].sort()).toEqual([...TOOLBAR_ACTIONS].sort());
        // Focus moves into the menu, onto its first action that was not already in the row.
        const first = await page.evaluate(() => document.activeElement?.textContent ?? '');
        expect(row.map((text) => text.trim())).not.toContain(first);
        expect(TOOLBAR_ACTIONS).toContain(first);
        // Each action of the menu is on screen and not covered.
        for (const button of await shownButtons(page).all()) {
          const hit = await button.evaluate((element) => {
            const r = element.getBoundingClientRect();
            return document.elementFromPoint(r.x + r.width / 2, r.y + r.height / 2) === element;
          });
          expect(hit, `${await button.textContent()} can be pressed`).toBe(true);
        }
        await page.keyboard.press('Escape');
        await expect(more(page)).toHaveAttribute('aria-expanded', 'false');
        await expect(more(page)).toBeFocused();
        expect(await shownButtons(page).allTextContents()).toEqual(row);
        // An action taken from the menu closes it (Copy link is in it at every narrow width).
        await more(page).click();
        await toolbar(page).getByRole('button', { name: 'Copy link' }).click();
        await expect(more(page)).toHaveAttribute('aria-expanded', 'false');
        await expect(page.getByRole('button', { name: 'Export JSON' })).toBeHidden();
      });
      await page.goto('about:blank');
      await openApp(page, '#fig=pitolli-6');
      if (viewport.width === 390) {
        await test.step('with Fig. 6 open the page stays within 5 screens', async () => {
          await expect(page.getByRole('slider', { name: 'h (right)' })).toBeVisible();
          expect(await page.evaluate(() => document.documentElement.scrollHeight)).toBeLessThanOrEqual(5 * 844);
        });
      }
      await test.step('no card is a scroll box of its own, with every card open', async () => {
        await openEveryCard(page);
        await expect(page.locator('.points-table')).toBeVisible();
        expect(await nestedScrollBoxes(page)).toEqual([]);
      });
    });
  });
}

test('on a laptop every card starts open', async ({ page }) => {
  await page.setViewportSize({ width: 1280, height: 800 });
  await openApp(page);
  await expect(page.locator('.fold-toggle')).toHaveCount(6);
  for (const toggle of await page.locator('.fold-toggle').all()) await expect(toggle).toHaveAttribute('aria-expanded', 'true');
  await expect(more(page)).toBeHidden();
});
