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

/** The session's two tabs: the one under test, and a second one editing the same browser's storage. */
interface Tabs {
  readonly page: Page;
  readonly other: Page;
}

type Step = (page: Page, random: () => number, tabs: Tabs) => Promise<void>;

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
  [8, 'second tab edits', async (_page, random, { other }) => {
    const count = (await design(other)).points.length;
    await controlPoint(other, 1 + Math.floor(random() * count)).focus();
    await other.keyboard.press(pick(random, ['ArrowRight', 'ArrowUp', 'Shift+ArrowDown', 'ArrowLeft']));
  }],
  [3, 'storage fails', async (_page, random, tabs) => {
    await (random() < 0.5 ? tabs.page : tabs.other).evaluate(() => {
      (window as unknown as { storageFault: boolean }).storageFault = true;
    });
  }],
  [4, 'storage works again', async (_page, _random, tabs) => {
    await heal(tabs);
  }],
];

/** Makes every write to localStorage in this page throw QuotaExceededError while window.storageFault is set. */
function storageFaults(): void {
  const setItem = Storage.prototype.setItem;
  Storage.prototype.setItem = function faulty(this: Storage, key: string, value: string): void {
    if ((window as unknown as { storageFault?: boolean }).storageFault) throw new DOMException('The quota has been exceeded.', 'QuotaExceededError');
    setItem.call(this, key, value);
  };
}

async function heal({ page, other }: Tabs): Promise<void> {
  for (const tab of [page, other]) {
    await tab.evaluate(() => {
      (window as unknown as { storageFault: boolean }).storageFault = false;
    });
  }
}

/** Every tab record in storage: its design, when it was edited, and whether its tab has gone. */
const tabRecords = (page: Page) => page.evaluate(() =>
  Object.keys(localStorage)
    .filter((key) => key.startsWith('ripplet/tab/'))
    .map((key) => JSON.parse(localStorage.getItem(key)!) as { design: Design; at: number; closed: boolean }));
const lastDesign = (page: Page) => page.evaluate(() => JSON.parse(localStorage.getItem('ripplet/autosave') ?? 'null')?.design ?? null);
const plain = (d: Design): Design => JSON.parse(JSON.stringify(d)) as Design;

test('a seeded session of 300 random edits, with a second tab and storage faults, draws what the core computes, loses no design, reopens exactly and undoes to the start', async ({ page, context }) => {
  // 300 edits in two tabs, three reopenings and up to 100 undos: generous, for a loaded machine.
  test.setTimeout(300_000);
  const random = mulberry32(SEED);
  const total = steps.reduce((sum, [weight]) => sum + weight, 0);
  const chooseStep = (): readonly [number, string, Step] => {
    let r = random() * total;
    for (const step of steps) if ((r -= step[0]) < 0) return step;
    return steps[steps.length - 1]!;
  };

  await context.addInitScript(storageFaults);
  await openApp(page, DEFAULT_HASH);
  const start = await design(page);
  const other = await context.newPage();
  await openApp(other);
  const tabs: Tabs = { page, other };
  const done = new Map<string, number>();
  for (let i = 0; i < ACTIONS; i++) {
    const [, name, run] = chooseStep();
    done.set(name, (done.get(name) ?? 0) + 1);
    await run(page, random, tabs);
  }
  await heal(tabs);
  test.info().annotations.push({ type: 'actions', description: JSON.stringify(Object.fromEntries(done)) });
  expect(done.size, 'every kind of action ran').toBe(steps.length);

  await expect.poll(() => drawnVersusCore(page), { timeout: 15_000 }).toBeLessThanOrEqual(1e-5);
  const final = await state(page);
  expect(final.design, 'the session changed the design').not.toEqual(start);

  // Once storage works again (a failed write is retried), each tab's own key holds its design, and the shared
  // last design is the newer of the two edits.
  const otherFinal = await design(other);
  await expect.poll(async () => (await tabRecords(page)).map((r) => r.design), { timeout: 10_000 }).toEqual(expect.arrayContaining([plain(final.design), plain(otherFinal)]));
  const records = await tabRecords(page);
  const newest = records.reduce((a, b) => (b.at > a.at ? b : a));
  await expect.poll(() => lastDesign(page)).toEqual(newest.design);

  // Reopened from the link in the address bar the design is exactly the same; from the autosave alone, the newest.
  const link = formatHash(final.design);
  await expect.poll(() => page.evaluate(() => location.hash)).toBe(link);
  for (const [hash, expected] of [[link, final.design], ['', newest.design]] as const) {
    const reopened = await context.newPage();
    await openApp(reopened, hash);
    expect(await design(reopened), `reopened with ${hash === '' ? 'the autosave' : 'the link'}`).toEqual(expected);
    await reopened.close({ runBeforeUnload: true });
  }

  // The second tab closes; a new tab opens the newest design, and the second tab's is open or kept in Saved designs.
  await other.close({ runBeforeUnload: true });
  const after = await context.newPage();
  await openApp(after);
  const saved = await after.evaluate(() => (JSON.parse(localStorage.getItem('ripplet/designs') ?? '{"designs": []}') as { designs: { design: Design }[] }).designs.map((d) => d.design));
  expect([await design(after), await design(page), ...saved], 'the second tab’s design is kept').toContainEqual(otherFinal);
  await after.close();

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
