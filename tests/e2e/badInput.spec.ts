import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { controlPoint, curve, curveData, DEFAULT_HASH, openApp, pathPoints } from './app';
import type { Design } from '../../src/state/types';

type Ripplet = { state(): { design: Design; history: { past: readonly unknown[] } }; frame(): { level: number; capped: boolean } | null };

const design = (page: Page): Promise<Design> => page.evaluate(() => (window as unknown as { ripplet: Ripplet }).ripplet.state().design);
const undoSteps = (page: Page): Promise<number> => page.evaluate(() => (window as unknown as { ripplet: Ripplet }).ripplet.state().history.past.length);

/** The default scene, written out by hand: Pitolli h = 0.5, N = 2, M = 3 on the closed polygon Π_c. */
const DEFAULT: Design = {
  scheme: { family: 'pitolli', h: 0.5, N: 2, M: 3 },
  points: [[0, 0], [1, 0], [0.5, 2 / 3], [1, 1], [0, 1]],
  closed: true,
  ends: 'free',
  level: 'auto',
};

/** The app still works: the curve is drawn and an arrow key moves a point and redraws it. */
async function stillWorks(page: Page): Promise<void> {
  await expect(curve(page)).toHaveAttribute('d', /^M/);
  const before = await curveData(page);
  const first = (await design(page)).points[0]!;
  await controlPoint(page, 1).focus();
  await page.keyboard.press('ArrowUp');
  await expect.poll(async () => (await design(page)).points[0]).toEqual([first[0], Math.round((first[1] + 0.01) * 1e4) / 1e4]);
  await expect.poll(() => curveData(page)).not.toBe(before);
}

const POINTS = 'pts=0,0;1,0;0.5,0.6667;1,1;0,1';

// Every refusal's words are checked in tests/unit/state/startup.test.ts; here, two links through the whole page.
const links: readonly { readonly what: string; readonly hash: string; readonly message: string }[] = [
  { what: 'malformed', hash: `#family=pitolli&h=%E0%A4%A&N=2&M=3&${POINTS}`, message: "malformed percent-encoding in 'h=%E0%A4%A'" },
  { what: 'level 13', hash: `#family=pitolli&h=0.5&N=2&M=3&level=13&${POINTS}`, message: "level must be auto or a whole number from 0 to 12, got '13'" },
];

for (const { what, hash, message } of links) {
  test(`a ${what} share link says why it was not opened and shows the default design`, async ({ page }) => {
    const started = Date.now();
    await openApp(page, hash);
    await expect(page.getByRole('alert')).toContainText(`The shared link was not opened: ${message}. Showing the default design instead.`);
    expect(await design(page)).toEqual(DEFAULT);
    await stillWorks(page);
    expect(Date.now() - started, 'the page did not freeze').toBeLessThan(10_000);
  });
}

test('a share link with 10^6 points is refused unread, by its length, without freezing the page', async ({ page }) => {
  await openApp(page, DEFAULT_HASH);
  const before = await design(page);
  const started = Date.now();
  // Through hashchange: a 4 MB URL is past what a navigation may carry, but the fragment can be set in the page.
  const length = await page.evaluate(() => {
    const hash = `#family=pitolli&h=0.5&N=2&M=3&closed=1&pts=${Array.from({ length: 1e6 }, () => '0,0').join(';')}`;
    location.hash = hash;
    return hash.length;
  });
  // 43 characters before the points, then 10^6 three-character points and 10^6 − 1 separators.
  expect(length).toBe(43 + 4e6 - 1);
  await expect(page.getByRole('alert')).toContainText(`The link was not opened: the link is ${length} characters long; at most 200000`);
  expect(await design(page)).toEqual(before);
  expect(Date.now() - started).toBeLessThan(10_000);
  await stillWorks(page);
});

test('level 12 through a link is drawn at level 9, the highest within 2^18 curve points, without freezing', async ({ page }) => {
  const started = Date.now();
  await openApp(page, `#family=pitolli&h=0.5&N=2&M=3&closed=1&level=12&${POINTS}`);
  // 5 points, M = 3: 5·3^9 = 98 415 ≤ 2^18 = 262 144 < 5·3^10 = 295 245.
  await expect.poll(async () => pathPoints(await curveData(page)).length).toBe(5 * 3 ** 9);
  expect((await design(page)).level).toBe(12);
  expect(Date.now() - started).toBeLessThan(15_000);
  await stillWorks(page);
});

test('level 12 through a link says that the level was lowered', async ({ page }) => {
  await openApp(page, `#family=pitolli&h=0.5&N=2&M=3&closed=1&level=12&${POINTS}`);
  await expect.poll(async () => pathPoints(await curveData(page)).length).toBe(5 * 3 ** 9);
  await expect(page.getByText(/Level lowered to 9|drawing level 9/).first()).toBeVisible({ timeout: 3000 });
});

const files: readonly { readonly what: string; readonly text: string; readonly message: string }[] = [
  { what: 'not JSON', text: '{"format": "ripplet/1", "scheme": ', message: 'the file is not JSON' },
  { what: 'a wrong format version', text: '{"format": "ripplet/2", "scheme": {"family": "bspline", "N": 2, "M": 2}}', message: "format must be 'ripplet/1', got 'ripplet/2'" },
  { what: 'a __proto__ key', text: '{"format": "ripplet/1", "__proto__": {"polluted": true}}', message: "the file has a forbidden key '__proto__' at the top level" },
  {
    what: 'huge numbers',
    text: JSON.stringify({ format: 'ripplet/1', scheme: { family: 'bspline', N: 2, M: 2 }, closed: true, ends: 'free', controlPoints: [[0, 0], [1, 0], [1, 1], ['HUGE', 0]], level: 'auto' }).replace('"HUGE"', '1e400'),
    message: 'controlPoints[3][0]: x must be a finite number',
  },
];

for (const { what, text, message } of files) {
  test(`a JSON file with ${what} is refused with its message and changes nothing`, async ({ page }) => {
    await openApp(page, DEFAULT_HASH);
    await controlPoint(page, 2).focus();
    await page.keyboard.press('ArrowRight');
    await expect.poll(async () => (await design(page)).points[1]).toEqual([1.01, 0]);
    const before = await design(page);
    const steps = await undoSteps(page);

    const [chooser] = await Promise.all([page.waitForEvent('filechooser'), page.getByRole('button', { name: 'Import JSON', exact: true }).click()]);
    await chooser.setFiles({ name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from(text) });
    await expect(page.getByRole('alert')).toContainText(`The file 'bad.json' was not opened: ${message}`);
    expect(await design(page)).toEqual(before);
    expect(await undoSteps(page)).toBe(steps);
    expect(await page.evaluate(() => ({} as Record<string, unknown>).polluted)).toBeUndefined();
    await stillWorks(page);
  });
}

test('a dropped file that is not .json is refused and changes nothing', async ({ page }) => {
  await openApp(page);
  const transfer = await page.evaluateHandle(() => {
    const data = new DataTransfer();
    data.items.add(new File(['hello'], 'notes.txt', { type: 'text/plain' }));
    return data;
  });
  await page.locator('.app-main').dispatchEvent('dragover', { dataTransfer: transfer });
  await page.locator('.app-main').dispatchEvent('drop', { dataTransfer: transfer });
  await expect(page.getByRole('alert')).toContainText("The file 'notes.txt' was not opened: only \"ripplet/1\" .json files can be dropped here");
  expect(await design(page)).toEqual(DEFAULT);
});

// The box's messages for empty, too large and fractional values are checked in the DOM tier
// (tests/unit/ui/controls/paramSliders.test.ts); here, what only a browser does: its number box reads typed text as
// empty, and Enter commits it, with the app around it still working.
const entries: readonly { readonly what: string; readonly type: (page: Page) => Promise<void>; readonly message: string }[] = [
  { what: 'text', type: (page) => page.getByLabel('N value', { exact: true }).pressSequentially('abc'), message: 'N must be a whole number from 2 to 12; the box is empty' },
];

for (const { what, type, message } of entries) {
  test(`the number box beside a slider given ${what} shows its message and changes nothing`, async ({ page }) => {
    await openApp(page);
    const box = page.getByLabel('N value', { exact: true });
    await box.fill('');
    await type(page);
    await box.press('Enter');
    await expect(page.locator('.param[data-param="N"] .param-error')).toHaveText(message);
    await expect(page.getByRole('status').filter({ hasText: message })).toBeVisible();
    expect(await design(page)).toEqual(DEFAULT);
    expect(await undoSteps(page)).toBe(0);
    await stillWorks(page);
  });
}
