import type { Page } from '@playwright/test';
import { test, expect } from './fixtures';
import { curveData, DEFAULT_HASH, openApp, pathPoints } from './app';
import { chooseStep, mulberry32, SESSION_STEPS } from './sessionSteps';
import { limitPoints, makeMask, openCurveEPI } from '../../src/core/index';
import { formatHash } from '../../src/state/hash';
import type { AppState, Design } from '../../src/state/types';

// Every step is quick; a stuck one fails fast instead of eating the test's time.
test.use({ actionTimeout: 3000 });

type Ripplet = { state(): AppState; frame(): { level: number } | null };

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

test('a seeded session of 300 random edits draws what the core computes, reopens exactly and undoes to the start', async ({ page, context }) => {
  // 300 edits, two reopenings and up to 100 undos: generous, for a loaded machine.
  test.setTimeout(240_000);
  const random = mulberry32(SEED);

  await openApp(page, DEFAULT_HASH);
  const start = await design(page);
  const done = new Map<string, number>();
  for (let i = 0; i < ACTIONS; i++) {
    const { name, run } = chooseStep(random);
    done.set(name, (done.get(name) ?? 0) + 1);
    await run(page, random);
  }
  test.info().annotations.push({ type: 'actions', description: JSON.stringify(Object.fromEntries(done)) });
  expect(done.size, 'every kind of action ran').toBe(SESSION_STEPS.length);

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
