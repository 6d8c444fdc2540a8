import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { hashParams, openApp, setSlider } from './app';

type Scheme = Record<string, unknown>;
interface Course { step: number; lesson: { title: string; steps: unknown[] } | null }
const state = (page: Page) => page.evaluate(() => {
  const s = (window as unknown as { ripplet: { state(): { design: { scheme: Scheme; points: number[][] }; course: Course; teach: { lessons: { figure: string | null } } } } }).ripplet.state();
  return { scheme: s.design.scheme, points: s.design.points, step: s.course.step, lesson: s.course.lesson?.title ?? null, figure: s.teach.lessons.figure };
});

const player = (page: Page) => page.getByRole('region', { name: 'Lesson', exact: true });

async function openBuiltin(page: Page, title: string): Promise<void> {
  await page.getByRole('button', { name: 'Lessons', exact: true }).click();
  const dialog = page.getByRole('dialog', { name: 'Lessons' });
  await expect(dialog).toBeVisible();
  await dialog.getByRole('button', { name: title, exact: true }).click();
  await expect(dialog).toBeHidden();
}

test('a built-in lesson steps through its states; a task turns into Task done after the edit it asks for, with hints', async ({ page }) => {
  // Four steps, two figures, a task and its hints: a whole lesson, longer than one check.
  test.slow();
  await openApp(page);
  await openBuiltin(page, 'What h does to a curve and to φ');
  const bar = player(page);
  await expect(bar.getByText('Step 1 of 4', { exact: true })).toBeVisible();
  await expect(bar.getByRole('heading', { name: 'One mask, one parameter' })).toBeVisible();
  await expect(bar.getByText('Pitolli §3, (24)–(25)')).toBeVisible();
  // The step's maths is MathML, its TeX kept as alttext: a_{k} has a subscript k.
  const display = bar.locator('.course-text math[display="block"]');
  await expect(display).toHaveAttribute('alttext', /^a_\{k\} = h b_\{k,N,M\}/);
  await expect(display.locator('msub').first()).toContainText('k');
  await expect(bar.getByRole('button', { name: 'Previous step' })).toBeDisabled();

  // The step opens the design its link text names: h = 3/4, N = 2, M = 2.
  await expect.poll(async () => (await state(page)).scheme).toMatchObject({ h: 0.75, N: 2, M: 2 });
  await expect(bar.getByRole('status')).toContainText('Not done yet');
  const hint = bar.getByRole('button', { name: 'Hint', exact: true });
  await expect(hint).toHaveAccessibleDescription('Hint 1 of 2');
  await hint.click();
  await expect(bar.locator('.course-hints li')).toHaveCount(1);
  await expect(bar.locator('.course-hints li').first()).toContainText('The h slider is in the Controls');
  await expect(hint).toHaveAccessibleDescription('Hint 2 of 2');
  await hint.click();
  await expect(bar.locator('.course-hints li')).toHaveCount(2);
  await expect(hint).toBeDisabled();

  expect(await setSlider(page, 'h', 0.25)).toBe(0.25);
  await expect(bar.getByRole('status')).toContainText('Task done');

  // Reset step puts the step's state back, and the task is open again.
  await bar.getByRole('button', { name: 'Reset step' }).click();
  await expect.poll(async () => (await state(page)).scheme).toMatchObject({ h: 0.75 });
  await expect(bar.getByRole('status')).toContainText('Not done yet');

  await bar.getByRole('button', { name: 'Next step' }).click();
  await expect(bar.getByText('Step 2 of 4', { exact: true })).toBeVisible();
  await expect.poll(async () => (await state(page)).figure).toBe('pitolli-4');
  // Fig. 4's φ at h = 3/4 is a ripplet: ≥ 0 and totally positive (Pitolli Th. 3.1), so its task is done as it opens.
  await expect(bar.getByRole('status')).toContainText('Task done');

  await bar.getByRole('button', { name: 'Next step' }).click();
  await expect(bar.getByText('Step 3 of 4', { exact: true })).toBeVisible();
  await expect.poll(async () => (await state(page)).figure).toBe('pitolli-6');
  await expect(bar.locator('.course-task')).toBeHidden();
  await expect(bar.getByRole('button', { name: 'Hint', exact: true })).toBeHidden();

  await bar.getByRole('button', { name: 'Next step' }).click();
  await expect(bar.getByText('Step 4 of 4', { exact: true })).toBeVisible();
  await expect(bar.getByRole('button', { name: 'Next step' })).toBeDisabled();
  await expect(bar.getByRole('status')).toContainText('Not done yet');
  await bar.getByRole('button', { name: 'Previous step' }).click();
  await expect(bar.getByText('Step 3 of 4', { exact: true })).toBeVisible();
});

test('each step opens as one undo step: Undo after Next step gives back the edited state of the step before', async ({ page }) => {
  await openApp(page);
  await openBuiltin(page, 'What h does to a curve and to φ');
  const bar = player(page);
  await expect.poll(async () => (await state(page)).scheme).toMatchObject({ h: 0.75 });
  await setSlider(page, 'h', 0.25);
  await expect.poll(async () => (await state(page)).scheme).toMatchObject({ h: 0.25 });
  await bar.getByRole('button', { name: 'Next step' }).click();
  await expect.poll(async () => (await state(page)).figure).toBe('pitolli-4');
  await page.getByRole('button', { name: 'Undo', exact: true }).click();
  await expect.poll(async () => (await state(page)).scheme).toMatchObject({ h: 0.25, N: 2, M: 2 });
  await expect.poll(async () => (await state(page)).figure).toBeNull();
});

test('a reload at step 3 lands on step 3, and the link says lesson= and step=', async ({ page }) => {
  test.slow();
  await openApp(page);
  await openBuiltin(page, 'The dilation M and smoothness');
  const bar = player(page);
  await bar.getByRole('button', { name: 'Next step' }).click();
  await bar.getByRole('button', { name: 'Next step' }).click();
  await expect(bar.getByText('Step 3 of 5', { exact: true })).toBeVisible();
  await expect.poll(async () => (await hashParams(page)).get('step')).toBe('3');
  expect((await hashParams(page)).get('lesson')).toBe('dilation-smoothness');
  expect((await hashParams(page)).get('fig')).toBe('pitolli-5');
  await page.reload();
  await expect(bar.getByText('Step 3 of 5', { exact: true })).toBeVisible();
  await expect(bar.getByRole('heading', { name: 'M = 3: C¹ ripplets' })).toBeVisible();
  await expect.poll(async () => (await state(page)).figure).toBe('pitolli-5');
  expect((await state(page)).lesson).toBe('The dilation M and smoothness');
});

test('lesson= and step= alone open that step of a built-in lesson with its state', async ({ page }) => {
  await openApp(page, '#lesson=dilation-smoothness&step=4');
  const bar = player(page);
  await expect(bar.getByText('Step 4 of 5', { exact: true })).toBeVisible();
  await expect.poll(async () => (await state(page)).scheme).toMatchObject({ h: 0.5, N: 2, M: 2 });
  // φ_{1/2,2,2} is C⁰ only (Pitolli §3): the task is open until M = 3 makes it C¹.
  await expect(bar.getByRole('status')).toContainText('Not done yet');
  await setSlider(page, 'M', 3);
  await expect(bar.getByRole('status')).toContainText('Task done');
});

test('← and → step through a lesson in Present', async ({ page }) => {
  await openApp(page, '#lesson=h-and-phi&step=1&present=1');
  const bar = player(page);
  await expect(bar.getByText('Step 1 of 4', { exact: true })).toBeVisible();
  await page.locator('body').focus();
  await page.keyboard.press('ArrowRight');
  await expect(bar.getByText('Step 2 of 4', { exact: true })).toBeVisible();
  await page.keyboard.press('ArrowRight');
  await expect(bar.getByText('Step 3 of 4', { exact: true })).toBeVisible();
  await page.keyboard.press('ArrowLeft');
  await expect(bar.getByText('Step 2 of 4', { exact: true })).toBeVisible();
});
