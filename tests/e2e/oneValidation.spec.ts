import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { controlPoint, hashParams, openApp } from './app';
import type { Design } from '../../src/state/types';

type Ripplet = { state(): { design: Design; teach: { lessons: { sweep: readonly number[] | null } } } };
const design = (page: Page): Promise<Design> => page.evaluate(() => (window as unknown as { ripplet: Ripplet }).ripplet.state().design);
const sweep = (page: Page) => page.evaluate(() => (window as unknown as { ripplet: Ripplet }).ripplet.state().teach.lessons.sweep);

const DEFAULT: Design = { scheme: { family: 'pitolli', h: 0.5, N: 2, M: 3 }, points: [[0, 0], [1, 0], [0.5, 2 / 3], [1, 1], [0, 1]], closed: true, ends: 'free', level: 'auto' };
const ONE_POINT = { scheme: { family: 'bspline', N: 2, M: 2 }, points: [[0, 0]], closed: true, ends: 'free', level: 'auto' };
const TOO_FEW = 'a closed curve needs at least 2 control points (at most 5000), got 1';

/** Every notice on the page, errors and others. */
const notices = (page: Page) => page.locator('.notice-text').allTextContents();

test('a one-point design is refused at every door: link, file, autosave and saved design', async ({ page }) => {
  await openApp(page, '#family=bspline&N=2&M=2&closed=1&pts=0,0');
  await expect(page.getByRole('alert')).toContainText(`The shared link was not opened: pts: ${TOO_FEW}. Showing the default design instead.`);
  expect(await design(page)).toEqual(DEFAULT);

  const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.getByRole('button', { name: 'Import JSON', exact: true }).click()]);
  const file = { format: 'ripplet/1', scheme: ONE_POINT.scheme, closed: true, ends: 'free', controlPoints: [[0, 0]], level: 'auto' };
  await chooser.setFiles({ name: 'one.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(file)) });
  await expect(page.getByRole('alert')).toContainText(`The file 'one.json' was not opened: controlPoints: ${TOO_FEW}`);
  expect(await design(page)).toEqual(DEFAULT);

  await page.evaluate(([record, list]) => {
    localStorage.clear();
    localStorage.setItem('ripplet/autosave', record!);
    localStorage.setItem('ripplet/designs', list!);
  }, [JSON.stringify({ format: 'ripplet/1', design: ONE_POINT }), JSON.stringify({ format: 'ripplet/1', designs: [{ name: 'Dot', design: ONE_POINT }] })]);
  await page.goto('about:blank');
  await openApp(page);
  expect(await design(page)).toEqual(DEFAULT);
  await expect.poll(() => notices(page)).toContainEqual(`The autosave is damaged (design: points: ${TOO_FEW}); it was set aside under Saved designs → Damaged.`);
  await expect.poll(() => notices(page)).toContainEqual(`The saved design 'Dot' is damaged (design: points: ${TOO_FEW}); it was set aside under Damaged.`);
  await page.getByRole('button', { name: 'Saved designs', exact: true }).click();
  const dialog = page.getByRole('dialog', { name: 'Saved designs' });
  await expect(dialog.getByText('No saved designs yet.')).toBeVisible();
  await expect(dialog.getByText("the saved design 'Dot' (damaged)")).toBeVisible();
  await expect(dialog.getByText('the autosave (damaged)')).toBeVisible();
});

test('a sweep value of 1e+21, which no scheme can draw, is dropped and named; the app reopens its own link', async ({ page }) => {
  await openApp(page, '#family=pitolli&h=0.5&N=2&M=3&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1&sweep=0.5,1e+21');
  await expect.poll(() => sweep(page)).toEqual([0.5]);
  await expect.poll(() => notices(page)).toContainEqual(expect.stringMatching(/sweep lists h = 1e21, which this scheme cannot draw/));
  await expect.poll(async () => (await hashParams(page)).get('sweep')).toBe('0.5');
  const link = await page.evaluate(() => location.hash);
  expect(link).not.toContain('+');
  await page.goto('about:blank');
  await openApp(page, link);
  expect(await sweep(page)).toEqual([0.5]);
  expect(await notices(page)).not.toContainEqual(expect.stringMatching(/not opened|cannot draw/));
});

// The other refusals' words are checked in tests/unit/state/startup.test.ts; one goes through the page.
const messages: readonly { readonly hash: string; readonly message: string }[] = [
  { hash: '#family=gpp&m=4&h=5&l=1e308', message: 'The shared link was not opened: scheme: l must be a number from -2 to 6; 1e308 is too large. Showing the default design instead.' },
];

for (const { hash, message } of messages) {
  test(`a link (${hash}) is refused in the project's words, naming the right field once, with one full stop`, async ({ page }) => {
    await openApp(page, hash);
    await expect(page.getByRole('alert')).toContainText(message);
    const texts = await notices(page);
    for (const text of texts) {
      expect(text).not.toMatch(/\.\.|Invalid (type|key)|Expected .* but received|'1e 0'/);
    }
  });
}

test('a typed 1e+0 reads as 1', async ({ page }) => {
  await openApp(page, '#family=pitolli&h=1e+0&N=2&M=3');
  expect((await design(page)).scheme).toEqual({ family: 'pitolli', h: 1, N: 2, M: 3 });
  // The next edit writes the link again, in the form the reader takes back.
  await controlPoint(page, 1).focus();
  await page.keyboard.press('ArrowUp');
  await expect.poll(async () => (await hashParams(page)).get('h')).toBe('1');
});
