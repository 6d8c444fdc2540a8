import type { Page } from '@playwright/test';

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

type Step = (page: Page, random: () => number) => Promise<void>;

const pick = <T>(random: () => number, items: readonly T[]): T => items[Math.floor(random() * items.length)]!;
const handle = (page: Page, k: number) => page.locator(`svg[aria-label="Curve editor"] [aria-label="Control point ${k}"]`);
const pointCount = (page: Page) => page.evaluate(() => (window as unknown as { ripplet: { state(): { design: { points: unknown[] } } } }).ripplet.state().design.points.length);

async function inside(page: Page, random: () => number): Promise<[number, number]> {
  const box = (await page.locator('svg[aria-label="Curve editor"]').boundingBox())!;
  return [box.x + 40 + random() * (box.width - 80), box.y + 40 + random() * (box.height - 80)];
}

/** The edits of a session, with their weights: what a user does, quickly and at random. */
const STEPS: readonly (readonly [number, string, Step])[] = [
  [18, 'drag', async (page, random) => {
    const box = await handle(page, 1 + Math.floor(random() * (await pointCount(page)))).boundingBox();
    if (box === null) return;
    const [x, y] = await inside(page, random);
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move(x, y, { steps: 3 });
    await page.mouse.up();
  }],
  [12, 'slider keys', async (page, random) => {
    const sliders = page.getByRole('slider');
    await sliders.nth(Math.floor(random() * (await sliders.count()))).focus();
    await page.keyboard.press(pick(random, ['ArrowRight', 'ArrowLeft', 'ArrowUp', 'ArrowDown']));
  }],
  [6, 'number box', async (page, random) => {
    const boxes = page.locator('input.param-number');
    const box = boxes.nth(Math.floor(random() * (await boxes.count())));
    await box.fill(pick(random, ['2', '3', '0.75', '1.5', '4', '-1', '99', '1e3', '']));
    await box.press('Enter');
  }],
  [9, 'insert', async (page, random) => {
    const [x, y] = await inside(page, random);
    await page.mouse.dblclick(x, y);
  }],
  [7, 'Delete', async (page, random) => {
    await handle(page, 1 + Math.floor(random() * (await pointCount(page)))).focus();
    await page.keyboard.press('Delete');
  }],
  [5, 'arrow nudge', async (page, random) => {
    await handle(page, 1 + Math.floor(random() * (await pointCount(page)))).focus();
    await page.keyboard.press(pick(random, ['ArrowRight', 'Shift+ArrowUp', 'ArrowDown', 'Shift+ArrowLeft']));
  }],
  [6, 'scheme', async (page, random) => {
    await page.getByRole('combobox', { name: 'Scheme', exact: true }).selectOption(pick(random, ['bspline', 'pitolli', 'gpp', 'gpp-l']));
  }],
  [5, 'Closed', async (page) => {
    await page.getByRole('checkbox', { name: 'Closed', exact: true }).click();
  }],
  [22, 'undo', async (page) => {
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.keyboard.press('Control+z');
  }],
  [10, 'redo', async (page, random) => {
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.keyboard.press(random() < 0.5 ? 'Control+y' : 'Control+Shift+z');
  }],
];

export interface SessionResult {
  readonly actions: number;
  /** Tasks over 50 ms on the page's main thread, and the action that each followed. */
  readonly longTasks: readonly { readonly after: string; readonly ms: number }[];
}

/**
 * `actions` seeded random edits on an open app page, as fast as Playwright sends them, with the long tasks
 * (a PerformanceObserver installed before load puts them in window.__longTasks) attributed to the action
 * that ran before each. A step that times out (a point off screen) is skipped.
 */
export async function randomSession(page: Page, seed: number, actions: number): Promise<SessionResult> {
  const random = mulberry32(seed);
  const total = STEPS.reduce((sum, [weight]) => sum + weight, 0);
  const longTasks: { after: string; ms: number }[] = [];
  page.setDefaultTimeout(2000);
  for (let i = 0; i < actions; i++) {
    let r = random() * total;
    const step = STEPS.find(([weight]) => (r -= weight) < 0) ?? STEPS[STEPS.length - 1]!;
    await step[2](page, random).catch(() => undefined);
    const found = await page.evaluate(() => {
      const w = window as unknown as { __longTasks: number[] };
      const tasks = w.__longTasks.filter((ms) => ms > 50);
      w.__longTasks = [];
      return tasks;
    });
    for (const ms of found) longTasks.push({ after: step[1], ms });
  }
  return { actions, longTasks };
}
