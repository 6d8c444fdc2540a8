import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { controlPoint, curveData, DEFAULT_HASH, openApp, pathPoints } from './app';
import { limitPoints, makeMask, openCurveEPI } from '../../src/core/index';
import { formatHash } from '../../src/state/hash';
import type { AppState, Design } from '../../src/state/types';

// Every step is quick; a stuck one fails fast instead of eating the test's time.
test.use({ actionTimeout: 3000 });

type Ripplet = { state(): AppState; frame(): { level: number } | null };

/** Tommy Ettinger's mulberry32: a tiny seeded generator of floats in [0, 1). */
function mulberry32(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const SEED = 20240611;
const ACTIONS = 300;
/** The reducer keeps this many undo steps; undoing everything reaches the start only below it. */
const MAX_HISTORY = 200;

const state = (page: Page) => page.evaluate(() => {
  const { design, history } = (window as unknown as { ripplet: Ripplet }).ripplet.state();
  return { design, past: history.past.length };
});
const design = async (page: Page): Promise<Design> => (await state(page)).design;
const frameLevel = (page: Page) => page.evaluate(() => (window as unknown as { ripplet: Ripplet }).ripplet.frame()?.level ?? null);
const button = (page: Page, name: string) => page.getByRole('button', { name, exact: true });

/** The curve the core computes for a design at a level: the worker's choice of method, made here independently. */
function coreCurve(d: Design, level: number): Float64Array {
  const points = Float64Array.from(d.points.flat());
  const mask = makeMask(d.scheme);
  return !d.closed && d.ends === 'interpolate' ? openCurveEPI(points, mask, level) : limitPoints(points, mask, level, { closed: d.closed });
}

/** The largest gap between the drawn curve and the core's, or a reason they cannot be compared yet. */
async function drawnVersusCore(page: Page): Promise<number | string> {
  const [d, level, data] = [await design(page), await frameLevel(page), await curveData(page)];
  if (level === null) return 'no frame';
  const drawn = pathPoints(data);
  const expected = coreCurve(d, level);
  if (drawn.length * 2 !== expected.length) return `${drawn.length} drawn points, ${expected.length / 2} computed`;
  let worst = 0;
  drawn.forEach(([x, y], i) => {
    worst = Math.max(worst, Math.abs(x - expected[2 * i]!), Math.abs(y - expected[2 * i + 1]!));
  });
  return worst;
}

type Step = (page: Page, random: () => number) => Promise<void>;

const pick = <T>(random: () => number, items: readonly T[]): T => items[Math.floor(random() * items.length)]!;

async function editorBox(page: Page) {
  return (await page.locator('svg[aria-label="Curve editor"]').boundingBox())!;
}

async function randomInside(page: Page, random: () => number): Promise<[number, number]> {
  const box = await editorBox(page);
  return [box.x + 40 + random() * (box.width - 80), box.y + 40 + random() * (box.height - 80)];
}

const steps: readonly (readonly [number, string, Step])[] = [
  [18, 'drag', async (page, random) => {
    const count = (await design(page)).points.length;
    const handle = await controlPoint(page, 1 + Math.floor(random() * count)).boundingBox();
    if (handle === null) return;
    const [tx, ty] = await randomInside(page, random);
    await page.mouse.move(handle.x + handle.width / 2, handle.y + handle.height / 2);
    await page.mouse.down();
    await page.mouse.move(tx, ty, { steps: 3 });
    await page.mouse.up();
  }],
  [12, 'slider keys', async (page, random) => {
    const sliders = page.getByRole('slider');
    const slider = sliders.nth(Math.floor(random() * (await sliders.count())));
    await slider.focus();
    await page.keyboard.press(pick(random, ['ArrowRight', 'ArrowLeft', 'ArrowUp', 'ArrowDown']));
  }],
  [6, 'number box', async (page, random) => {
    const boxes = page.locator('input.param-number');
    const box = boxes.nth(Math.floor(random() * (await boxes.count())));
    await box.fill(pick(random, ['2', '3', '0.75', '1.5', '4', '-1', '99', '1e3', '']));
    await box.press('Enter');
  }],
  [9, 'double-click insert', async (page, random) => {
    const [x, y] = await randomInside(page, random);
    await page.mouse.dblclick(x, y);
  }],
  [7, 'Delete', async (page, random) => {
    const count = (await design(page)).points.length;
    await controlPoint(page, 1 + Math.floor(random() * count)).focus();
    await page.keyboard.press('Delete');
  }],
  [5, 'arrow nudge', async (page, random) => {
    const count = (await design(page)).points.length;
    await controlPoint(page, 1 + Math.floor(random() * count)).focus();
    await page.keyboard.press(pick(random, ['ArrowRight', 'Shift+ArrowUp', 'ArrowDown', 'Shift+ArrowLeft']));
  }],
  [6, 'scheme', async (page, random) => {
    await page.getByRole('combobox', { name: 'Scheme', exact: true }).selectOption(pick(random, ['bspline', 'pitolli', 'gpp', 'gpp-l']));
  }],
  [5, 'closed', async (page) => {
    await page.getByRole('checkbox', { name: 'Closed', exact: true }).click();
  }],
  [22, 'undo', async (page, random) => {
    if (random() < 0.5) {
      // Forced: the button's state follows the next animation frame, and a click on a disabled button does nothing.
      await button(page, 'Undo').click({ force: true });
      return;
    }
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.keyboard.press('Control+z');
  }],
  [10, 'redo', async (page, random) => {
    if (random() < 0.5) {
      await button(page, 'Redo').click({ force: true });
      return;
    }
    await page.evaluate(() => (document.activeElement as HTMLElement | null)?.blur());
    await page.keyboard.press(random() < 0.5 ? 'Control+y' : 'Control+Shift+z');
  }],
];

test('a seeded session of 300 random edits draws what the core computes, reopens exactly and undoes to the start', async ({ page, context }) => {
  // 300 edits, two reopenings and up to 100 undos: generous, for a loaded machine.
  test.setTimeout(240_000);
  const random = mulberry32(SEED);
  const total = steps.reduce((sum, [weight]) => sum + weight, 0);
  const chooseStep = (): readonly [number, string, Step] => {
    let r = random() * total;
    for (const step of steps) if ((r -= step[0]) < 0) return step;
    return steps[steps.length - 1]!;
  };

  await openApp(page, DEFAULT_HASH);
  const start = await design(page);
  const done = new Map<string, number>();
  for (let i = 0; i < ACTIONS; i++) {
    const [, name, run] = chooseStep();
    done.set(name, (done.get(name) ?? 0) + 1);
    await run(page, random);
  }
  test.info().annotations.push({ type: 'actions', description: JSON.stringify(Object.fromEntries(done)) });
  expect(done.size, 'every kind of action ran').toBe(steps.length);

  await expect.poll(() => drawnVersusCore(page), { timeout: 15_000 }).toBeLessThanOrEqual(1e-5);
  const final = await state(page);
  expect(final.design, 'the session changed the design').not.toEqual(start);

  // Reopened from the autosave alone, and from the link in the address bar, the design is exactly the same.
  await expect
    .poll(() => page.evaluate(() => JSON.parse(localStorage.getItem('ripplet/autosave') ?? 'null')?.design ?? null))
    .toEqual(JSON.parse(JSON.stringify(final.design)));
  const link = formatHash(final.design);
  await expect.poll(() => page.evaluate(() => location.hash)).toBe(link);
  for (const hash of ['', link]) {
    const reopened = await context.newPage();
    await openApp(reopened, hash);
    expect(await design(reopened), `reopened with ${hash === '' ? 'the autosave' : 'the link'}`).toEqual(final.design);
    await reopened.close();
  }

  // Undo until the button is disabled: every step back, to the start design.
  expect(final.past, 'the session stays within the undo history').toBeLessThan(MAX_HISTORY);
  let presses = 0;
  while (presses <= MAX_HISTORY) {
    await page.waitForFunction(() => new Promise((resolve) => requestAnimationFrame(() => resolve(true))));
    if (await button(page, 'Undo').isDisabled()) break;
    await button(page, 'Undo').click();
    presses++;
  }
  expect(presses).toBe(final.past);
  expect(await design(page)).toEqual(start);
  await expect.poll(() => drawnVersusCore(page), { timeout: 15_000 }).toBeLessThanOrEqual(1e-5);
});
