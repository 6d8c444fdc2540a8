import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { controlPoint, curveData, DEFAULT_HASH, openApp, pathPoints } from './app';
import { chooseStep, mulberry32, pick, SESSION_STEPS, type WeightedStep } from './sessionSteps';
import { limitPoints, openCurveEPI } from '../../src/core/index';
import { makeMask } from '../../src/schemes/index';
import { formatLink } from '../../src/state/link/link';
import type { AppState, Design } from '../../src/state/types';

// Every step is quick; a stuck one fails fast instead of eating the test's time.
test.use({ actionTimeout: 3000 });

type Ripplet = { state(): AppState; frame(): { level: number } | null };

const SEED = 20240611;
// Every kind of edit runs a few times in 100; a longer session proves no more here (npm run bench runs one).
const ACTIONS = 100;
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

/** The shared edits, and three of this test's own: a second tab edits, and storage fails and heals. */
const steps: readonly WeightedStep<Tabs>[] = [
  ...SESSION_STEPS,
  { weight: 8, name: 'second tab edits', run: async (_page, random, { other }) => {
    const count = (await design(other)).points.length;
    await controlPoint(other, 1 + Math.floor(random() * count)).focus();
    await other.keyboard.press(pick(random, ['ArrowRight', 'ArrowUp', 'Shift+ArrowDown', 'ArrowLeft']));
  } },
  { weight: 3, name: 'storage fails', run: async (_page, random, tabs) => {
    await (random() < 0.5 ? tabs.page : tabs.other).evaluate(() => {
      (window as unknown as { storageFault: boolean }).storageFault = true;
    });
  } },
  { weight: 4, name: 'storage works again', run: async (_page, _random, tabs) => {
    await heal(tabs);
  } },
  { weight: 2, name: 'a link is pasted', run: async (page, random) => {
    const link = pick(random, PASTED_LINKS);
    await page.evaluate((hash) => {
      location.hash = hash;
    }, link);
    await expect.poll(() => page.evaluate(() => location.hash)).not.toBe('');
  } },
  { weight: 2, name: 'a hostile SVG file is opened', run: async (page, random) => {
    const file = pick(random, HOSTILE_SVGS);
    await page.locator('.points-card input[type=file]').setInputFiles({ name: 'hostile.svg', mimeType: 'image/svg+xml', buffer: Buffer.from(file) });
  } },
];

const PASTED_LINKS = [
  '#family=bspline&N=3&M=2&closed=1&pts=0,0;2,0;2,2;0,2',
  '#family=pitolli&h=0.25&N=2&M=2&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1',
  '#family=gpp&m=3&h=3.5&closed=0&pts=0,0;1,1;2,0;3,1',
  '#family=pitolli&h=NaN&N=2&M=3&closed=1&pts=0,0;1,0;1,1',
];

const SVG = 'xmlns="http://www.w3.org/2000/svg"';
const HOSTILE_SVGS = [
  `<!DOCTYPE svg [<!ENTITY e "${'x'.repeat(1000)}">]><svg ${SVG}><text>${'&e;'.repeat(5000)}</text><polygon points="0,0 1,0 1,1"/></svg>`,
  `<svg ${SVG}>${'<g transform="scale(1.001)">'.repeat(1500)}<polygon points="0,0 1,0 1,1 0,1"/>${'</g>'.repeat(1500)}</svg>`,
  `<svg ${SVG}><polygon points="${'1e400,'.repeat(2000)}0"/></svg>`,
];

/**
 * Records the longest task the page runs (the Long Tasks API, which sees every task of 50 ms or more, its
 * rendering included). A timer's heartbeat also counted the time the machine's two cores were busy elsewhere,
 * with the page idle: the second tab, the browser, the test runner.
 */
function taskWatch(): void {
  const w = window as unknown as { longestTask: number; taskObserver: PerformanceObserver };
  w.longestTask = 0;
  const note = (entries: PerformanceEntryList): void => {
    for (const entry of entries) w.longestTask = Math.max(w.longestTask, entry.duration);
  };
  w.taskObserver = new PerformanceObserver((list) => note(list.getEntries()));
  w.taskObserver.observe({ type: 'longtask' });
}
const longestTask = (page: Page, reset = false) => page.evaluate((again) => {
  const w = window as unknown as { longestTask: number; taskObserver: PerformanceObserver };
  for (const entry of w.taskObserver.takeRecords()) w.longestTask = Math.max(w.longestTask, entry.duration);
  const longest = w.longestTask;
  if (again) w.longestTask = 0;
  return longest;
}, reset);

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

test('a seeded session of 100 random edits, with a second tab and storage faults, draws what the core computes, loses no design, reopens exactly and undoes to the start', async ({ page, context }) => {
  // 100 edits in two tabs, three reopenings and up to 100 undos: generous, for a loaded machine.
  test.setTimeout(180_000);
  const random = mulberry32(SEED);

  await context.addInitScript(storageFaults);
  await page.addInitScript(taskWatch);
  await openApp(page, DEFAULT_HASH);
  // The page's own start (module evaluation, the first frame, the chunks after it) is not an action of the session.
  await page.locator('.points-card input[type=file]').waitFor({ state: 'attached' });
  await expect(page.getByRole('heading', { name: 'Figures' })).toBeVisible();
  await longestTask(page, true);
  const start = await design(page);
  const other = await context.newPage();
  await openApp(other);
  const tabs: Tabs = { page, other };
  const done = new Map<string, number>();
  for (let i = 0; i < ACTIONS; i++) {
    const { name, run } = chooseStep(random, steps);
    done.set(name, (done.get(name) ?? 0) + 1);
    await run(page, random, tabs);
  }
  await heal(tabs);
  test.info().annotations.push({ type: 'actions', description: JSON.stringify(Object.fromEntries(done)) });
  expect(done.size, 'every kind of action ran').toBe(steps.length);
  expect(await longestTask(page), 'no action froze the page for over 200 ms').toBeLessThanOrEqual(200);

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
  const link = formatLink(final.design);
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
