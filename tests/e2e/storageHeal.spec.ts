import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { controlPoint, openApp } from './app';
import type { Design } from '../../src/state/types';

type Ripplet = { state(): { design: Design } };
const design = (page: Page): Promise<Design> => page.evaluate(() => (window as unknown as { ripplet: Ripplet }).ripplet.state().design);

const square: Design = { scheme: { family: 'bspline', N: 2, M: 2 }, points: [[0, 0], [3, 0], [3, 2], [0, 2]], closed: true, ends: 'free', level: 'auto' };
const triangle: Design = { ...square, points: [[0, 0], [2, 0], [1, 2]] };

/** Puts values in storage, then reloads, as if an earlier session (or a broken extension) had left them. */
async function seed(page: Page, items: Record<string, string>): Promise<void> {
  // The page's own check of the other tabs reads the saved list once it has heard from them: done before the seed,
  // or it would set the seeded damage aside (and say so) in the page about to be reloaded.
  await page.evaluate(() => (window as unknown as { ripplet: { tabsChecked(): Promise<void> } }).ripplet.tabsChecked());
  await page.evaluate((entries) => {
    localStorage.clear();
    for (const [key, value] of Object.entries(entries)) localStorage.setItem(key, value);
  }, items);
  await page.reload();
  await expect(page.locator('svg[aria-label="Curve editor"] path.curve')).toHaveAttribute('d', /^M/);
}

const savedList = (designs: readonly unknown[]) => JSON.stringify({ format: 'ripplet/1', designs });

test('one damaged saved design leaves the others usable, is listed as damaged with Delete, and Save works', async ({ page }) => {
  await openApp(page);
  const damagedEntry = { name: 'Broken', design: { ...square, points: [[0, 0], ['x', 1]] } };
  await seed(page, { 'ripplet/designs': savedList([{ name: 'Square', design: square }, damagedEntry, { name: 'Triangle', design: triangle }]) });
  // Whoever reads the list first sets the entry aside and says so, once: the tab's check of the other tabs' designs
  // (after the page loads, on its own) or Saved designs, if it is opened before that. Waiting for the page's notice
  // takes the race away; a modal dialog opened first would hide that notice from the accessibility tree.
  const told = "The saved design 'Broken' is damaged (design: points[1][0]: x must be a number); it was set aside under Damaged.";
  await expect(page.getByRole('status').filter({ hasText: told })).toHaveCount(1);
  await page.getByRole('button', { name: 'Saved designs', exact: true }).click();
  const dialog = page.getByRole('dialog', { name: 'Saved designs' });
  await expect(dialog.getByRole('button', { name: 'Open Square', exact: true })).toBeVisible();
  await expect(dialog.getByRole('button', { name: 'Open Triangle', exact: true })).toBeVisible();
  await expect(dialog.getByText("the saved design 'Broken' (damaged)")).toBeVisible();
  // Told once: the dialog does not say it again.
  await expect(dialog.getByRole('status')).not.toContainText('Broken');

  await dialog.getByLabel('Name', { exact: true }).fill('Default');
  await dialog.getByRole('button', { name: 'Save', exact: true }).click();
  await expect(dialog.getByText("Saved 'Default'.")).toBeVisible();
  await dialog.getByRole('button', { name: 'Open Triangle', exact: true }).click();
  await expect.poll(() => design(page)).toEqual(triangle);

  // Kept raw, apart from the list, until deleted.
  const kept = await page.evaluate(() => Object.keys(localStorage).filter((key) => key.startsWith('ripplet/recovery/')).map((key) => localStorage.getItem(key)));
  expect(kept.map((raw) => JSON.parse(raw!) as unknown)).toEqual([damagedEntry]);
  await page.getByRole('button', { name: 'Saved designs', exact: true }).click();
  await dialog.getByRole('button', { name: "Delete damaged the saved design 'Broken'", exact: true }).click();
  await expect(dialog.getByText('(damaged)')).toHaveCount(0);
  await expect(dialog.getByRole('button', { name: /^Open / })).toHaveCount(3);
  expect(await page.evaluate(() => Object.keys(localStorage).filter((key) => key.startsWith('ripplet/recovery/')))).toEqual([]);
});

// A few of the corrupt values a careless hand leaves; tests/unit/state/recovery.test.ts tries every kind.
const CORRUPT: readonly string[] = ['', 'null', '{"format": "ripplet/2", "designs": []}', '{"format": "ripplet/1", "designs": [1, 2]}', '{"format": "ripplet/1", "designs": ['];

for (const raw of CORRUPT) {
  test(`a corrupt list of saved designs (${raw || 'empty'}) is set aside and saving works again`, async ({ page }) => {
    await openApp(page);
    await seed(page, { 'ripplet/designs': raw });
    await page.getByRole('button', { name: 'Saved designs', exact: true }).click();
    const dialog = page.getByRole('dialog', { name: 'Saved designs' });
    await dialog.getByLabel('Name', { exact: true }).fill('Fresh');
    await dialog.getByRole('button', { name: 'Save', exact: true }).click();
    await expect(dialog.getByRole('button', { name: 'Open Fresh', exact: true })).toBeVisible();
    const kept = await page.evaluate(() => Object.keys(localStorage).filter((key) => key.startsWith('ripplet/recovery/')).map((key) => localStorage.getItem(key)));
    // An entry that is not a design is set aside on its own; a list that cannot be read, whole.
    expect(kept.join('|')).toContain(raw === '{"format": "ripplet/1", "designs": [1, 2]}' ? '1' : raw);
  });
}

test('a damaged autosave under a link is set aside, not replaced by the next edit, and the app says so', async ({ page }) => {
  await openApp(page);
  const raw = JSON.stringify({ format: 'ripplet/1', design: { ...square, points: [[0, 0]] } });
  await page.evaluate((text) => {
    localStorage.clear();
    localStorage.setItem('ripplet/autosave', text);
  }, raw);
  await page.goto('about:blank');
  await openApp(page, '#family=bspline&N=2&M=2&closed=1&pts=0,0;3,0;3,2;0,2');
  await expect(page.getByRole('status').filter({ hasText: 'Opened the shared link (the autosave is damaged (design: points: a closed curve needs at least 2 control points (at most 5000), got 1)' })).toContainText('set aside under Saved designs → Damaged');
  await controlPoint(page, 2).focus();
  await page.keyboard.press('ArrowUp');
  await expect.poll(() => page.evaluate(() => JSON.parse(localStorage.getItem('ripplet/autosave') ?? 'null')?.design?.points?.[1])).toEqual([3, 0.01]);
  const kept = await page.evaluate(() => Object.keys(localStorage).filter((key) => key.startsWith('ripplet/recovery/')).map((key) => localStorage.getItem(key)));
  expect(kept).toEqual([raw]);
  await page.getByRole('button', { name: 'Saved designs', exact: true }).click();
  await expect(page.getByRole('dialog', { name: 'Saved designs' }).getByText('the autosave (damaged)')).toBeVisible();
});

test('a damaged autosave without a link opens the default design, says why, and is kept', async ({ page }) => {
  await openApp(page);
  await page.evaluate(() => {
    localStorage.clear();
    localStorage.setItem('ripplet/autosave', '{"format": "ripplet/1", "design": {"scheme": {"family": "pitolli", "h": 0.5, "N": 2, "M": 3}');
  });
  await page.goto('about:blank');
  await openApp(page);
  await expect(page.getByRole('status').filter({ hasText: /^The autosave is not JSON/ })).toContainText('it was set aside under Saved designs → Damaged.');
  expect((await design(page)).scheme).toEqual({ family: 'pitolli', h: 0.5, N: 2, M: 3 });
});
