import type { Locator, Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { hashParams, openApp, setSlider } from './app';

type Scheme = Record<string, unknown>;
const state = (page: Page) => page.evaluate(() => {
  const s = (window as unknown as { ripplet: { state(): { design: { scheme: Scheme }; course: { step: number; lesson: { title: string; steps: { title: string }[] } | null }; teach: { lessons: { figure: string | null } } } } }).ripplet.state();
  return { scheme: s.design.scheme, step: s.course.step, title: s.course.lesson?.title ?? null, steps: s.course.lesson?.steps.map((x) => x.title) ?? [], figure: s.teach.lessons.figure };
});

const player = (page: Page) => page.getByRole('region', { name: 'Lesson', exact: true });
const editor = (page: Page) => page.getByRole('region', { name: 'Lesson editor', exact: true });
const field = (box: Locator, name: string) => box.getByRole('textbox', { name, exact: true });

async function newLesson(page: Page): Promise<void> {
  await page.getByRole('button', { name: 'Lessons', exact: true }).click();
  await page.getByRole('dialog', { name: 'Lessons' }).getByRole('button', { name: 'New lesson', exact: true }).click();
  await expect(editor(page)).toBeVisible();
}

/** Add step, then the new step's fields, typed in place. */
async function addStep(page: Page, title: string, text: string): Promise<void> {
  const box = editor(page);
  const before = (await state(page)).steps.length;
  await box.getByRole('button', { name: 'Add step', exact: true }).click();
  await expect.poll(async () => (await state(page)).steps.length).toBe(before + 1);
  await field(box, 'Title').fill(title);
  await field(box, 'Text').fill(text);
}

test('a three-step lesson written through the UI opens from its copied link in a new browser context, with the same steps and states', async ({ page, context, browser }) => {
  test.slow();
  await context.grantPermissions(['clipboard-read', 'clipboard-write']);
  await openApp(page);
  await newLesson(page);
  const box = editor(page);
  await expect(player(page).getByText('Step 0 of 0', { exact: true })).toBeVisible();
  await field(box, 'Lesson title').fill('Three steps of h');

  // Step 1: h = 1/4, with a task (h in [0.2, 0.3]) and two hints; its text is previewed with its maths as MathML.
  expect(await setSlider(page, 'h', 0.25)).toBe(0.25);
  await addStep(page, 'One', 'Set $h = \\frac{1}{4}$ and look at **φ**.');
  await field(box, 'Section it teaches').fill('Pitolli §3');
  const preview = box.getByRole('region', { name: 'Preview' });
  await expect(preview.locator('math mfrac')).toHaveCount(1);
  await expect(preview.locator('strong')).toHaveText('φ');
  await box.getByRole('combobox', { name: 'Check', exact: true }).selectOption('param-range');
  await field(box, 'Argument min').fill('0.2');
  await field(box, 'Argument min').press('Tab');
  await field(box, 'Argument max').fill('0.3');
  await field(box, 'Argument max').press('Tab');
  await field(box, 'Task').fill('Keep $h$ near a quarter.');
  await field(box, 'Hints, one per line').fill('The h slider.\nType 0.25.');
  await expect(preview).toContainText('h lies in [0.2, 0.3]');
  await expect(player(page).getByRole('status')).toContainText('Task done');

  // Written out of order, then put in order: "Three" (M = 2) before "Two" (Fig. 5), then Move step up.
  expect(await setSlider(page, 'M', 2)).toBe(2);
  await addStep(page, 'Three', 'M is 2 here.');
  await page.getByRole('region', { name: 'Teaching', exact: true }).getByRole('button', { name: 'Pitolli Fig. 5', exact: true }).click();
  await expect.poll(async () => (await state(page)).figure).toBe('pitolli-5');
  await addStep(page, 'Two', 'Fig. 5: the $C^1$ ripplets.');
  expect((await state(page)).steps).toEqual(['One', 'Three', 'Two']);
  await box.getByRole('button', { name: 'Move step up 3' }).click();
  await expect.poll(async () => (await state(page)).steps).toEqual(['One', 'Two', 'Three']);

  // A fourth step, deleted again.
  await box.getByRole('button', { name: '3. Three' }).click();
  await addStep(page, 'Scratch', 'Gone soon.');
  await expect.poll(async () => (await state(page)).steps).toEqual(['One', 'Two', 'Three', 'Scratch']);
  await box.getByRole('button', { name: 'Delete step 4' }).click();
  await expect.poll(async () => (await state(page)).steps).toEqual(['One', 'Two', 'Three']);

  // The address bar carries the lesson as it is written.
  await expect.poll(async () => (await hashParams(page)).get('lesson') ?? '').toMatch(/^1\.[A-Za-z0-9_-]+$/);

  await box.getByRole('button', { name: 'Copy lesson link', exact: true }).click();
  await expect(page.getByText('Copied the lesson link', { exact: false })).toBeVisible();
  const link = await page.evaluate(() => navigator.clipboard.readText());
  expect(new URLSearchParams(new URL(link).hash.slice(1)).get('step')).toBe('1');

  const other = await browser.newContext();
  try {
    const student = await other.newPage();
    await student.goto(link);
    const bar = player(student);
    await expect(bar.getByText('Step 1 of 3', { exact: true })).toBeVisible();
    await expect(bar.getByText('Three steps of h', { exact: true })).toBeVisible();
    await expect(bar.getByRole('heading', { name: 'One', exact: true })).toBeVisible();
    await expect(bar.getByText('Pitolli §3', { exact: true })).toBeVisible();
    await expect(bar.locator('.course-text math mfrac')).toHaveCount(1);
    await expect.poll(async () => (await state(student)).scheme).toMatchObject({ family: 'pitolli', h: 0.25, M: 3 });
    await expect(bar.getByRole('status')).toContainText('Task done');
    await bar.getByRole('button', { name: 'Hint', exact: true }).click();
    await expect(bar.locator('.course-hints li')).toHaveText(['The h slider.']);

    await bar.getByRole('button', { name: 'Next step', exact: true }).click();
    await expect(bar.getByText('Step 2 of 3', { exact: true })).toBeVisible();
    await expect(bar.getByRole('heading', { name: 'Two', exact: true })).toBeVisible();
    await expect.poll(async () => (await state(student)).figure).toBe('pitolli-5');
    await expect(bar.locator('.course-task')).toBeHidden();

    await bar.getByRole('button', { name: 'Next step', exact: true }).click();
    await expect(bar.getByText('Step 3 of 3', { exact: true })).toBeVisible();
    await expect(bar.getByRole('heading', { name: 'Three', exact: true })).toBeVisible();
    await expect.poll(async () => (await state(student)).scheme).toMatchObject({ family: 'pitolli', h: 0.25, M: 2 });
    await expect.poll(async () => (await state(student)).figure).toBeNull();
    // A reload in the student's tab stays on step 3.
    await expect.poll(async () => (await hashParams(student)).get('step')).toBe('3');
    await student.reload();
    await expect(bar.getByText('Step 3 of 3', { exact: true })).toBeVisible();
  } finally {
    await other.close();
  }
});

/** A lesson with `count` steps whose texts do not compress: far too long for one link. */
function longLesson(count: number): string {
  let seed = 7;
  const letters = 'abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789';
  const noise = (n: number) => Array.from({ length: n }, () => {
    seed = (seed * 48271) % 2147483647;
    return letters[seed % letters.length];
  }).join('');
  const steps = Array.from({ length: count }, (_, i) => ({ title: `Long ${i + 1}`, text: noise(3900), state: `family=pitolli&h=0.${i + 1}&N=2&M=3` }));
  return JSON.stringify({ format: 'ripplet-lesson/1', title: 'A long lecture', steps }, null, 2);
}

test('a lesson too long for a link says so and offers Export lesson; Import lesson opens the file, and refuses a damaged one', async ({ page }) => {
  test.slow();
  await openApp(page);
  const json = longLesson(6);
  await page.getByRole('button', { name: 'Lessons', exact: true }).click();
  let chooser = page.waitForEvent('filechooser');
  await page.getByRole('dialog', { name: 'Lessons' }).getByRole('button', { name: 'Import lesson', exact: true }).click();
  await (await chooser).setFiles({ name: 'long.lesson.json', mimeType: 'application/json', buffer: Buffer.from(json) });
  const bar = player(page);
  await expect(bar.getByText('Step 1 of 6', { exact: true })).toBeVisible();
  await expect(bar.getByRole('heading', { name: 'Long 1', exact: true })).toBeVisible();
  await expect.poll(async () => (await state(page)).scheme).toMatchObject({ h: 0.1 });

  await bar.getByRole('button', { name: 'Edit lesson', exact: true }).click();
  const box = editor(page);
  await box.getByRole('button', { name: 'Copy lesson link', exact: true }).click();
  await expect(box.getByRole('status')).toContainText(/This lesson is too long for a link \([\d,]+ characters packed; at most 16,000\)\. Export lesson saves it as a file/);
  await expect(box.getByRole('button', { name: 'Export lesson', exact: true })).toBeFocused();
  // The address bar leaves a lesson it cannot carry out, rather than cutting it.
  expect((await hashParams(page)).get('lesson')).toBeNull();

  const download = page.waitForEvent('download');
  await box.getByRole('button', { name: 'Export lesson', exact: true }).click();
  const file = await download;
  expect(file.suggestedFilename()).toBe('a-long-lecture.lesson.json');
  const chunks: Buffer[] = [];
  for await (const chunk of (await file.createReadStream())) chunks.push(chunk as Buffer);
  expect(JSON.parse(Buffer.concat(chunks).toString('utf8'))).toEqual(JSON.parse(json));

  // A damaged file is refused, naming what is wrong; the lesson and design shown stay.
  await page.getByRole('button', { name: 'Lessons', exact: true }).click();
  chooser = page.waitForEvent('filechooser');
  await page.getByRole('dialog', { name: 'Lessons' }).getByRole('button', { name: 'Import lesson', exact: true }).click();
  const damaged = JSON.parse(json) as { steps: { state: string }[] };
  damaged.steps[2]!.state = 'family=pitolli&h=banana';
  await (await chooser).setFiles({ name: 'bad.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(damaged)) });
  await expect(page.getByRole('alert')).toContainText("The lesson 'bad.json' was not opened: steps[2].state:");
  await expect(page.getByRole('alert')).toContainText('Nothing was changed.');
  expect(await state(page)).toMatchObject({ title: 'A long lecture', step: 0, scheme: { h: 0.1 } });
});

test('a damaged lesson link is refused with a message, and the design shown stays', async ({ page }) => {
  test.slow();
  await openApp(page);
  expect(await setSlider(page, 'h', 0.25)).toBe(0.25);
  await expect.poll(async () => (await hashParams(page)).get('h')).toBe('0.25');
  await page.evaluate(() => {
    location.hash = '#family=bspline&N=3&M=2&lesson=1.AAAAAAAAAAAA&step=2';
  });
  await expect(page.getByRole('alert')).toContainText('The lesson link was not opened: the packed lesson does not decompress');
  await expect(page.getByRole('alert')).toContainText('The design stays as it was.');
  expect((await state(page)).scheme).toMatchObject({ family: 'pitolli', h: 0.25 });
  await expect(player(page)).toBeHidden();
  await expect.poll(async () => (await hashParams(page)).get('h')).toBe('0.25');

  // Opened as a fresh page too (a new tab of the same browser, whose autosave holds h = 0.25): the message, no
  // lesson, and the autosaved design.
  await expect.poll(() => page.evaluate(() => localStorage.getItem('ripplet/autosave') ?? '')).toContain('0.25');
  const fresh = await page.context().newPage();
  await fresh.goto('./#lesson=1.AAAAAAAAAAAA&step=1');
  await expect(fresh.getByRole('alert')).toContainText('The lesson link was not opened: the packed lesson does not decompress');
  await expect(fresh.getByRole('alert')).toContainText('The design stays as it was.');
  await expect(player(fresh)).toBeHidden();
  await expect.poll(async () => (await state(fresh)).scheme).toMatchObject({ family: 'pitolli', h: 0.25 });
  expect((await hashParams(fresh)).get('lesson')).toBeNull();
  await fresh.close();
});
