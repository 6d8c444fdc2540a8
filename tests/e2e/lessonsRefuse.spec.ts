import { deflateRawSync } from 'node:zlib';
import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { hashParams, openApp, setSlider } from './app';

/*
 * Lesson links that cannot be opened, each on a fresh page (a new tab of a browser whose autosave holds h = 0.25):
 * a specific message, no lesson, and the last design kept. The packed links are made here with node's zlib, apart
 * from the app's codec.
 */

const player = (page: Page) => page.getByRole('region', { name: 'Lesson', exact: true });
const scheme = (page: Page) => page.evaluate(() => (window as unknown as { ripplet: { state(): { design: { scheme: Record<string, unknown> } } } }).ripplet.state().design.scheme);
const lessonShown = (page: Page) => page.evaluate(() => (window as unknown as { ripplet: { state(): { course: { lesson: unknown } } } }).ripplet.state().course.lesson !== null);
const pack = (json: string): string => `1.${deflateRawSync(Buffer.from(json, 'utf8')).toString('base64url')}`;

/** A page whose autosave holds h = 0.25, then a new tab opened at `hash`. */
async function freshTab(page: Page, hash: string): Promise<Page> {
  test.slow();
  await openApp(page);
  expect(await setSlider(page, 'h', 0.25)).toBe(0.25);
  await expect.poll(() => page.evaluate(() => localStorage.getItem('ripplet/autosave') ?? '')).toContain('0.25');
  const fresh = await page.context().newPage();
  await fresh.goto(`./${hash}`);
  await expect(fresh.locator('svg[aria-label="Curve editor"] path.curve')).toHaveAttribute('d', /^M/);
  return fresh;
}

async function expectRefused(fresh: Page, ...texts: string[]): Promise<void> {
  for (const text of texts) await expect(fresh.getByRole('alert')).toContainText(text);
  await expect(player(fresh)).toBeHidden();
  expect(await lessonShown(fresh)).toBe(false);
  expect(await scheme(fresh)).toMatchObject({ family: 'pitolli', h: 0.25 });
}

test('a link naming no built-in lesson is refused at start-up, naming the lessons there are, and the autosaved design stays', async ({ page }) => {
  const fresh = await freshTab(page, '#lesson=nosuch');
  await expectRefused(fresh, "lesson must be a built-in lesson (h-and-phi, dilation-smoothness, shape-preservation, blending-bbasis) or a packed lesson 1.…, got 'nosuch'", 'Showing your autosaved design instead.');
});

for (const bad of ['0', 'abc', '-2']) {
  test(`step=${bad} is refused at start-up with its own message, and the autosaved design stays`, async ({ page }) => {
    const fresh = await freshTab(page, `#lesson=h-and-phi&step=${bad}`);
    await expectRefused(fresh, `step must be a whole number from 1 to 999, got '${bad}'`, 'Showing your autosaved design instead.');
  });
}

test('step=99 of a four-step lesson says so and opens its last step', async ({ page }) => {
  const fresh = await freshTab(page, '#lesson=h-and-phi&step=99');
  await expect(fresh.getByRole('status').filter({ hasText: 'This lesson has 4 steps' })).toContainText('This lesson has 4 steps, and the link asked for step 99: showing step 4.');
  await expect(player(fresh).getByText('Step 4 of 4', { exact: true })).toBeVisible();
  await expect.poll(async () => (await hashParams(fresh)).get('step')).toBe('4');
});

test('a packed lesson whose JSON is not a valid lesson is refused at start-up, saying where it is wrong', async ({ page }) => {
  const lesson = { format: 'ripplet-lesson/1', title: 'Bad state', steps: [{ title: 'One', text: 'x', state: 'family=pitolli&h=banana' }] };
  const fresh = await freshTab(page, `#lesson=${pack(JSON.stringify(lesson))}&step=1`);
  await expectRefused(fresh, 'The lesson link was not opened: the lesson in it is not valid: steps[0].state:', 'The design stays as it was.');
  expect((await hashParams(fresh)).get('lesson')).toBeNull();
});

test('a packed lesson that is not JSON, or unpacks past the cap, is refused at start-up', async ({ page }) => {
  const notJson = await freshTab(page, `#lesson=${pack('{"format": "ripplet-lesson/1", "title": ')}&step=1`);
  await expectRefused(notJson, 'The lesson link was not opened: the packed lesson is not JSON');
  // Four megabytes of blanks deflate to a few kilobytes: the page stops unpacking at its cap.
  const bomb = await page.context().newPage();
  await bomb.goto(`./#lesson=${pack(`{"format":"ripplet-lesson/1"${' '.repeat(4 * 2 ** 20)}}`)}&step=1`);
  await expectRefused(bomb, 'The lesson link was not opened: the packed lesson unpacks to more than');
});

test('a fresh page at a link with a design and a damaged lesson shows that design without the lesson, and says so', async ({ page }) => {
  const fresh = await freshTab(page, '#family=bspline&N=3&M=2&lesson=1.AAAAAAAAAAAA&step=2');
  await expect(fresh.getByRole('alert')).toContainText('The lesson link was not opened: the packed lesson does not decompress');
  await expect(fresh.getByRole('alert')).toContainText('The link’s design is shown, without the lesson.');
  await expect.poll(() => scheme(fresh)).toMatchObject({ family: 'bspline', N: 3, M: 2 });
  await expect(player(fresh)).toBeHidden();
  await expect.poll(async () => (await hashParams(fresh)).get('lesson')).toBeNull();
  await expect.poll(async () => (await hashParams(fresh)).get('family')).toBe('bspline');
});
