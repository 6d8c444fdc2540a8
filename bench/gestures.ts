import type { Page } from '@playwright/test';

/** The gestures of the browser bench, each a series of inputs, one per animation frame. */
export type Gesture = 'drag' | 'h by keys' | 'h by pointer' | 'N by keys' | 'scheme switch';
export const GESTURES: readonly Gesture[] = ['drag', 'h by keys', 'h by pointer', 'N by keys', 'scheme switch'];

/** One input step: its input-to-paint time and the animation frames it waited for its result. */
export interface Step {
  readonly ms: number;
  readonly framesWaited: number;
}

export interface GestureRun {
  readonly steps: readonly Step[];
  /** Long tasks (> 50 ms) on the page's main thread during the gesture. */
  readonly longTasks: number;
}

const STEPS = 200;
const SWITCHES = 60;
// Enough presses on N that its p95 is not the second-worst of a handful: each new N is a new mask.
const N_PRESSES = 100;

/**
 * After each input's two frames, the page is left this long with nothing to do, so that Chromium stops its
 * frames and the next input starts one at once, as an input after a pause does. Sent right after a frame
 * instead, every input waited most of a frame for the next one, on the bare page as in the app: the bare
 * page then read ~30 ms where a plain page that draws in the frame its input asks for reads ~17 ms, and a
 * draw that ran past its frame went unseen.
 */
const IDLE_MS = 60;

const nextFrame = (page: Page) => page.evaluate(() => new Promise<void>((resolve) => requestAnimationFrame(() => resolve())));

/**
 * Whose figures a run reads: the page's own measures ('self', src/ui/latency.ts and its copy in baseline.js),
 * or the page-blind probe of probe.ts ('probe'), which the throttled run uses for both pages.
 */
export type Timing = 'self' | 'probe';

interface ProbeWindow {
  __longTasks: number[];
  __probe?: number[];
  __probeStarts?: number[];
}

/** Forgets the measures and long tasks so far. */
async function reset(page: Page): Promise<void> {
  await page.evaluate(() => {
    performance.clearMeasures('ripplet:input-to-paint');
    const w = window as unknown as ProbeWindow;
    w.__longTasks = [];
    if (w.__probe) w.__probe = [];
  });
}

/** The probe's inputs that changed nothing (a slider move within one step of its value) are dropped before the next step. */
const dropUnchanged = (page: Page) => page.evaluate(() => {
  const w = window as unknown as ProbeWindow;
  if (w.__probeStarts) w.__probeStarts = [];
});

/**
 * The measures of one step, taken together: one input step (a key press is keydown, input and change)
 * can make several; the step's time is that of its first event, the one that waited longest.
 */
async function takeStep(page: Page, timing: Timing): Promise<Step | null> {
  if (timing === 'probe') {
    const ms = await page.evaluate(() => {
      const w = window as unknown as ProbeWindow;
      const found = w.__probe ?? [];
      w.__probe = [];
      return found;
    });
    return ms.length === 0 ? null : { ms: Math.max(...ms), framesWaited: Number.NaN };
  }
  const entries = await page.evaluate(() => {
    const found = performance.getEntriesByName('ripplet:input-to-paint') as PerformanceMeasure[];
    performance.clearMeasures('ripplet:input-to-paint');
    return found.map((e) => ({ ms: e.duration, framesWaited: (e.detail as { framesWaited?: number } | null)?.framesWaited ?? Number.NaN }));
  });
  if (entries.length === 0) return null;
  return entries.reduce((a, b) => (b.ms > a.ms ? b : a));
}

/** Runs `step` `count` times, one per animation frame, and waits for the last frame to be measured. */
async function series(page: Page, count: number, step: (i: number) => Promise<void>, timing: Timing): Promise<GestureRun> {
  await reset(page);
  const steps: Step[] = [];
  for (let i = 0; i < count; i++) {
    if (timing === 'probe') await dropUnchanged(page);
    await step(i);
    await nextFrame(page);
    await nextFrame(page);
    const measured = await takeStep(page, timing);
    await page.waitForTimeout(IDLE_MS);
    if (measured) steps.push(measured);
  }
  await page.waitForTimeout(300);
  const tail = await takeStep(page, timing);
  if (tail) steps.push(tail);
  const longTasks = await page.evaluate(() => (window as unknown as { __longTasks: number[] }).__longTasks.filter((ms) => ms > 50).length);
  return { steps, longTasks };
}

async function centre(page: Page, label: string): Promise<[number, number]> {
  // The app names a point with its coordinates ("Control point 1 at (0, 0)"); the bare page without.
  const box = await page.locator(`svg[aria-label="Curve editor"] :is([aria-label="${label}"], [aria-label^="${label} at "])`).boundingBox();
  if (!box) throw new Error(`${label} is not on screen.`);
  return [box.x + box.width / 2, box.y + box.height / 2];
}

/** A drag of control point 1 around a small circle. */
async function drag(page: Page, steps: number, timing: Timing): Promise<GestureRun> {
  const [x, y] = await centre(page, 'Control point 1');
  await page.mouse.move(x, y);
  await page.mouse.down();
  const run = await series(page, steps, async (i) => {
    const angle = (2 * Math.PI * (i + 1)) / steps;
    await page.mouse.move(x + 40 * Math.sin(angle) + 10, y + 40 * (1 - Math.cos(angle)));
  }, timing);
  await page.mouse.up();
  return run;
}

/** Arrow keys on a slider: up for the first half, down for the second. */
async function keys(page: Page, name: string, count: number, timing: Timing): Promise<GestureRun> {
  await page.getByRole('slider', { name, exact: true }).focus();
  return series(page, count, (i) => page.keyboard.press(i % 20 < 10 ? 'ArrowRight' : 'ArrowLeft'), timing);
}

/** The h slider's thumb dragged back and forth around the middle. */
async function pointer(page: Page, steps: number, timing: Timing): Promise<GestureRun> {
  const box = await page.getByRole('slider', { name: 'h', exact: true }).boundingBox();
  if (!box) throw new Error('The h slider is not on screen.');
  const [x, y] = [box.x + box.width / 2, box.y + box.height / 2];
  await page.mouse.move(x, y);
  await page.mouse.down();
  const run = await series(page, steps, (i) => page.mouse.move(x + (box.width / 3) * Math.sin((2 * Math.PI * (i + 1)) / steps), y), timing);
  await page.mouse.up();
  return run;
}

/** The Scheme selector switched between B-spline and Pitolli. */
async function switchScheme(page: Page, switches: number, timing: Timing): Promise<GestureRun> {
  const select = page.getByRole('combobox', { name: 'Scheme', exact: true });
  return series(page, switches, (i) => select.selectOption(i % 2 === 0 ? 'bspline' : 'pitolli').then(() => undefined), timing);
}

/**
 * Runs one gesture. `scale` shortens it (the throttled run takes 0.4: 80 moves instead of 200), each gesture
 * keeping at least a few inputs.
 */
export function runGesture(page: Page, gesture: Gesture, scale = 1, timing: Timing = 'self'): Promise<GestureRun> {
  const count = (n: number) => Math.max(10, Math.round(n * scale));
  switch (gesture) {
    case 'drag':
      return drag(page, count(STEPS), timing);
    case 'h by keys':
      return keys(page, 'h', count(STEPS), timing);
    case 'h by pointer':
      return pointer(page, count(STEPS), timing);
    case 'N by keys':
      return keys(page, 'N', count(N_PRESSES), timing);
    case 'scheme switch':
      return switchScheme(page, count(SWITCHES), timing);
  }
}
