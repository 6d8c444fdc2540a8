import type { Page } from '@playwright/test';

// The random session's edits, shared by the end-to-end test (randomSession.spec.ts) and the bench
// (bench/session.ts). Only Playwright's types are imported, so that the bench can use it outside the test runner.

/** Tommy Ettinger's mulberry32: a tiny seeded generator of floats in [0, 1). */
export function mulberry32(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** One edit; `extra` is what a caller's own steps need besides the page (the shared ones take none). */
export type SessionStep<Extra = unknown> = (page: Page, random: () => number, extra: Extra) => Promise<void>;

/** A kind of edit, with its weight (how often a user does it) and its name. */
export interface WeightedStep<Extra = unknown> {
  readonly weight: number;
  readonly name: string;
  readonly run: SessionStep<Extra>;
}

export const pick = <T>(random: () => number, items: readonly T[]): T => items[Math.floor(random() * items.length)]!;
const handle = (page: Page, k: number) => page.locator(`svg[aria-label="Curve editor"] .handle[data-index="${k - 1}"]`);
const button = (page: Page, name: string) => page.getByRole('button', { name, exact: true });
const pointCount = (page: Page) =>
  page.evaluate(() => (window as unknown as { ripplet: { state(): { design: { points: unknown[] } } } }).ripplet.state().design.points.length);
const randomPoint = async (page: Page, random: () => number) => handle(page, 1 + Math.floor(random() * (await pointCount(page))));
const blur = (page: Page) => page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());

async function randomInside(page: Page, random: () => number): Promise<[number, number]> {
  const box = (await page.locator('svg[aria-label="Curve editor"]').boundingBox())!;
  return [box.x + 40 + random() * (box.width - 80), box.y + 40 + random() * (box.height - 80)];
}

/** The edits of a session: what a user does, quickly and at random. */
export const SESSION_STEPS: readonly WeightedStep[] = [
  { weight: 18, name: 'drag', run: async (page, random) => {
    const box = await (await randomPoint(page, random)).boundingBox();
    if (box === null) return;
    const [x, y] = await randomInside(page, random);
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(x, y, { steps: 3 });
    await page.mouse.up();
  } },
  { weight: 12, name: 'slider keys', run: async (page, random) => {
    const sliders = page.getByRole('slider');
    await sliders.nth(Math.floor(random() * (await sliders.count()))).focus();
    await page.keyboard.press(pick(random, ['ArrowRight', 'ArrowLeft', 'ArrowUp', 'ArrowDown']));
  } },
  { weight: 6, name: 'number box', run: async (page, random) => {
    const boxes = page.locator('input.param-number');
    const box = boxes.nth(Math.floor(random() * (await boxes.count())));
    await box.fill(pick(random, ['2', '3', '0.75', '1.5', '4', '-1', '99', '1e3', '']));
    await box.press('Enter');
  } },
  { weight: 9, name: 'double-click insert', run: async (page, random) => {
    const [x, y] = await randomInside(page, random);
    await page.mouse.dblclick(x, y);
  } },
  { weight: 7, name: 'Delete', run: async (page, random) => {
    await (await randomPoint(page, random)).focus();
    await page.keyboard.press('Delete');
  } },
  { weight: 5, name: 'arrow nudge', run: async (page, random) => {
    await (await randomPoint(page, random)).focus();
    await page.keyboard.press(pick(random, ['ArrowRight', 'Shift+ArrowUp', 'ArrowDown', 'Shift+ArrowLeft']));
  } },
  { weight: 6, name: 'scheme', run: async (page, random) => {
    await page.getByRole('combobox', { name: 'Scheme', exact: true }).selectOption(pick(random, ['bspline', 'pitolli', 'gpp', 'gpp-l']));
  } },
  { weight: 5, name: 'Closed', run: async (page) => {
    await page.getByRole('checkbox', { name: 'Closed', exact: true }).click();
  } },
  { weight: 22, name: 'undo', run: async (page, random) => {
    if (random() < 0.5) {
      // Forced: the button's state follows the next animation frame, and a click on a disabled button does nothing.
      await button(page, 'Undo').click({ force: true });
      return;
    }
    await blur(page);
    await page.keyboard.press('Control+z');
  } },
  { weight: 10, name: 'redo', run: async (page, random) => {
    if (random() < 0.5) {
      await button(page, 'Redo').click({ force: true });
      return;
    }
    await blur(page);
    await page.keyboard.press(random() < 0.5 ? 'Control+y' : 'Control+Shift+z');
  } },
];

/** Chooses the next of `steps` with the seeded generator, by weight. */
export function chooseStep<Extra>(random: () => number, steps: readonly WeightedStep<Extra>[]): WeightedStep<Extra> {
  const total = steps.reduce((sum, step) => sum + step.weight, 0);
  let r = random() * total;
  for (const step of steps) if ((r -= step.weight) < 0) return step;
  return steps[steps.length - 1]!;
}
