import type { BrowserContext, Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { controlPoint, openApp } from './app';
import type { Design } from '../../src/state/types';

type Ripplet = { state(): { design: Design } };
// Null while a reloaded page has not started yet.
const design = (page: Page): Promise<Design> => page.evaluate(() => (window as unknown as { ripplet?: Ripplet }).ripplet?.state().design ?? (null as unknown as Design));

/** Moves control point k by one arrow-key step and waits until the design holds it. */
async function nudge(page: Page, k: number, key: 'ArrowUp' | 'ArrowRight' | 'ArrowDown' | 'ArrowLeft'): Promise<Design> {
  const before = await design(page);
  await controlPoint(page, k).focus();
  await page.keyboard.press(key);
  await expect.poll(async () => JSON.stringify(await design(page))).not.toBe(JSON.stringify(before));
  return design(page);
}

/** The shared last design's point k − 1, as stored. */
const storedPoint = (page: Page, k: number) =>
  page.evaluate((i) => JSON.parse(localStorage.getItem('ripplet/autosave') ?? 'null')?.design?.points?.[i] ?? null, k - 1);

/** Opens the app without a link in a new tab of the same browser. */
async function newTab(context: BrowserContext): Promise<Page> {
  const page = await context.newPage();
  await openApp(page);
  return page;
}

/** Waits until the tab has looked at the others at start: what it keeps is kept, and what it offers is on screen. */
const tabsChecked = (page: Page): Promise<void> =>
  page.evaluate(() => (window as unknown as { ripplet: { tabsChecked(): Promise<void> } }).ripplet.tabsChecked());
const recovery = (page: Page) => page.getByRole('dialog', { name: 'Unsaved designs from other tabs' });

for (const order of ['A, then B', 'B, then A'] as const) {
  test(`two tabs edited and closed (${order}) lose nothing: the newest opens, the other is offered and kept in Saved designs`, async ({ context }) => {
    const a = await newTab(context);
    const editedA = await nudge(a, 1, 'ArrowUp');
    await expect.poll(() => storedPoint(a, 1)).toEqual(editedA.points[0]);
    const b = await newTab(context);
    expect(await design(b)).toEqual(editedA);
    const editedB = await nudge(b, 3, 'ArrowLeft');
    await expect.poll(() => storedPoint(b, 3)).toEqual(editedB.points[2]);
    // A edits again and closes at once: its last edit is written on pagehide, 400 ms early.
    const lastA = await nudge(a, 2, 'ArrowDown');
    if (order === 'A, then B') {
      await a.close({ runBeforeUnload: true });
      await b.close({ runBeforeUnload: true });
    } else {
      await b.close({ runBeforeUnload: true });
      await a.close({ runBeforeUnload: true });
    }

    const c = await newTab(context);
    // A's last edit is the newest of all: it opens; B's design is offered.
    expect(await design(c)).toEqual(lastA);
    const dialog = recovery(c);
    await expect(dialog).toBeVisible();
    await expect(dialog.getByRole('listitem')).toHaveCount(1);
    await dialog.getByRole('button', { name: /^Open Unsaved tab, / }).click();
    await expect.poll(() => design(c)).toEqual(editedB);
    await c.getByRole('button', { name: 'Undo', exact: true }).click();
    await expect.poll(() => design(c)).toEqual(lastA);
    // Offered or not, it is in Saved designs.
    await c.getByRole('button', { name: 'Saved designs', exact: true }).click();
    const saved = c.getByRole('dialog', { name: 'Saved designs' });
    await saved.getByRole('button', { name: /^Open Unsaved tab, / }).click();
    await expect.poll(() => design(c)).toEqual(editedB);
  });
}

test('a tab closed within 400 ms of an old edit does not write it over another tab’s newer design', async ({ context }) => {
  const a = await newTab(context);
  const b = await newTab(context);
  const editedA = await nudge(a, 1, 'ArrowUp');
  // B's edit comes after A's but is saved first; A closes before its own autosave timer runs.
  const editedB = await nudge(b, 2, 'ArrowRight');
  await expect.poll(() => storedPoint(b, 2)).toEqual(editedB.points[1]);
  await a.close({ runBeforeUnload: true });
  await b.close({ runBeforeUnload: true });
  const c = await newTab(context);
  expect(await design(c)).toEqual(editedB);
  await expect(recovery(c).getByRole('listitem')).toHaveCount(1);
  await recovery(c).getByRole('button', { name: /^Open Unsaved tab, / }).click();
  await expect.poll(() => design(c)).toEqual(editedA);
});

test('a tab hears when another tab saves a different design, and its own design is kept', async ({ context }) => {
  const a = await newTab(context);
  const b = await newTab(context);
  const ownA = await nudge(a, 1, 'ArrowUp');
  await nudge(b, 4, 'ArrowDown');
  await expect(a.getByRole('status').filter({ hasText: /^Another tab saved a different design at \d\d:\d\d\. Both are kept/ })).toBeVisible();
  expect(await design(a)).toEqual(ownA);
  await expect
    .poll(() => a.evaluate(() => Object.keys(localStorage).filter((key) => key.startsWith('ripplet/tab/')).map((key) => JSON.parse(localStorage.getItem(key)!).design.points[0])))
    .toContainEqual(ownA.points[0]);
});

test('a reloaded tab opens its own design again and offers nothing', async ({ page }) => {
  await openApp(page);
  const edited = await nudge(page, 2, 'ArrowUp');
  await expect.poll(() => storedPoint(page, 2)).toEqual(edited.points[1]);
  await page.reload();
  await expect.poll(() => design(page)).toEqual(edited);
  await tabsChecked(page);
  await expect(recovery(page)).toHaveCount(0);
  await page.goto('about:blank');
  await openApp(page);
  expect(await design(page)).toEqual(edited);
  await tabsChecked(page);
  await expect(recovery(page)).toHaveCount(0);
});

test('tabs that only looked at links, and closed without an edit, leave nothing to offer', async ({ context }) => {
  for (const hash of ['#fig=pitolli-1', '#fig=gpp-1']) {
    const page = await context.newPage();
    await openApp(page, hash);
    await page.close({ runBeforeUnload: true });
  }
  const c = await newTab(context);
  await tabsChecked(c);
  await expect(recovery(c)).toHaveCount(0);
  expect(await c.evaluate(() => localStorage.getItem('ripplet/designs'))).toBeNull();
});
