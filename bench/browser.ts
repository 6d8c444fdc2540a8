import { spawn, type ChildProcess } from 'node:child_process';
import { chromium, type Browser, type Page } from '@playwright/test';
import { quantile } from './timing';

/** A control-point drag, a keyboard sweep of the h slider, and a pointer sweep of the same slider. */
export type Gesture = 'drag' | 'slider' | 'slider (pointer)';
const GESTURES: readonly Gesture[] = ['drag', 'slider', 'slider (pointer)'];

export interface GestureRow {
  readonly scene: string;
  readonly gesture: Gesture;
  /** Input-to-paint measures recorded (one per input that reached the screen). */
  readonly samples: number;
  readonly p50: number;
  readonly p95: number;
  readonly longTasks: number;
  readonly baselineP95: number;
  /** p95 over the baseline page's p95 for the same gesture: the brief asks for at most 1.25. */
  readonly ratio: number;
}

const BASE = '/some/sub/path/ripplet/';
const MOVES = 200;
const ARGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--no-first-run', '--disable-sync'];

/** A share link for the stress scene: 400 control points on a wobbly circle, Pitolli N = 6, M = 3, level auto. */
export function stressHash(count = 400): string {
  const pts: string[] = [];
  for (let i = 0; i < count; i++) {
    const t = (2 * Math.PI * i) / count;
    const r = 1 + 0.15 * Math.sin(9 * t);
    pts.push(`${(r * Math.cos(t)).toFixed(4)},${(r * Math.sin(t)).toFixed(4)}`);
  }
  return `#family=pitolli&h=0.5&N=6&M=3&closed=1&level=auto&pts=${pts.join(';')}`;
}

/** Starts scripts/serve.mjs on `root` under the app's sub-path and resolves once it listens. */
function serve(root: string, port: number): Promise<ChildProcess> {
  const child = spawn(process.execPath, ['scripts/serve.mjs', '--port', String(port), '--root', root, '--base', BASE], { stdio: ['ignore', 'pipe', 'inherit'] });
  return new Promise((resolve, reject) => {
    child.once('error', reject);
    child.once('exit', (code) => reject(new Error(`serve.mjs for ${root} exited with ${code}`)));
    child.stdout!.once('data', () => resolve(child));
  });
}

// Installed before any page script: long tasks are counted from the first one.
const LONG_TASKS = `
  window.__longTasks = [];
  new PerformanceObserver((list) => { for (const e of list.getEntries()) window.__longTasks.push(e.duration); })
    .observe({ type: 'longtask', buffered: true });
`;

const nextFrame = (page: Page) => page.evaluate(() => new Promise<void>((resolve) => requestAnimationFrame(() => resolve())));

async function resetCounters(page: Page): Promise<void> {
  await page.evaluate(() => {
    performance.clearMeasures('ripplet:input-to-paint');
    (window as unknown as { __longTasks: number[] }).__longTasks = [];
  });
}

/** Waits for the last frames to be painted and returns the durations measured and the long-task count. */
async function collect(page: Page): Promise<{ durations: number[]; longTasks: number }> {
  await page.waitForTimeout(500);
  return page.evaluate(() => ({
    durations: performance.getEntriesByName('ripplet:input-to-paint').map((e) => e.duration),
    longTasks: (window as unknown as { __longTasks: number[] }).__longTasks.filter((d) => d > 50).length,
  }));
}

/** A 200-move drag of control point 1, one pointer move per animation frame. */
async function drag(page: Page): Promise<{ durations: number[]; longTasks: number }> {
  const handle = page.locator('svg[aria-label="Curve editor"] g.handle[data-index="0"]');
  const box = await handle.boundingBox();
  if (!box) throw new Error('Control point 1 is not on screen.');
  const x = box.x + box.width / 2;
  const y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await resetCounters(page);
  for (let i = 1; i <= MOVES; i++) {
    const angle = (2 * Math.PI * i) / MOVES;
    await page.mouse.move(x + 40 * Math.sin(angle) + 10, y + 40 * (1 - Math.cos(angle)));
    await nextFrame(page);
  }
  await page.mouse.up();
  return collect(page);
}

/** A 200-step sweep of the h slider by keyboard, one ArrowRight/ArrowLeft per animation frame. */
async function sweep(page: Page): Promise<{ durations: number[]; longTasks: number }> {
  const slider = page.getByRole('slider', { name: 'h', exact: true });
  await slider.focus();
  await resetCounters(page);
  for (let i = 0; i < MOVES; i++) {
    await page.keyboard.press(i < MOVES / 2 ? 'ArrowRight' : 'ArrowLeft');
    await nextFrame(page);
  }
  return collect(page);
}

/** A 200-move pointer drag of the h slider's thumb, back and forth around the middle, one move per animation frame. */
async function pointerSweep(page: Page): Promise<{ durations: number[]; longTasks: number }> {
  const box = await page.getByRole('slider', { name: 'h', exact: true }).boundingBox();
  if (!box) throw new Error('The h slider is not on screen.');
  const x = box.x + box.width / 2;
  const y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await resetCounters(page);
  for (let i = 1; i <= MOVES; i++) {
    await page.mouse.move(x + (box.width / 3) * Math.sin((2 * Math.PI * i) / MOVES), y);
    await nextFrame(page);
  }
  await page.mouse.up();
  return collect(page);
}

const run = (page: Page, gesture: Gesture) => (gesture === 'drag' ? drag(page) : gesture === 'slider' ? sweep(page) : pointerSweep(page));

async function open(browser: Browser, url: string, ready: (page: Page) => Promise<void>): Promise<Page> {
  // No service worker: its precaching after load would compete with the measured frames.
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, serviceWorkers: 'block' });
  await page.addInitScript(LONG_TASKS);
  await page.goto(url);
  await ready(page);
  await page.waitForTimeout(500);
  return page;
}

const curveDrawn = (page: Page) => page.waitForSelector('svg[aria-label="Curve editor"] path.curve[d^="M"]').then(() => undefined);

/**
 * Every gesture on the bare baseline page and on the built app in both scenes, in one browser.
 * RIPPLET_DIST names the built app's folder (default dist) and RIPPLET_BENCH_PORT the app's port (default 4391;
 * the baseline page takes the next one), so that several builds can be timed side by side.
 */
export async function browserBench(): Promise<GestureRow[]> {
  const port = Number(process.env.RIPPLET_BENCH_PORT ?? 4391);
  if (!Number.isInteger(port) || port < 1024 || port > 65534) throw new RangeError(`RIPPLET_BENCH_PORT must be an integer in 1024..65534; got ${process.env.RIPPLET_BENCH_PORT}.`);
  const app = await serve(process.env.RIPPLET_DIST ?? 'dist', port);
  const bare = await serve('bench', port + 1);
  const browser = await chromium.launch({ executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium', args: ARGS });
  try {
    const baselinePage = await open(browser, `http://127.0.0.1:${port + 1}${BASE}baseline.html`, async () => undefined);
    const baseline = {} as Record<Gesture, { durations: number[]; longTasks: number }>;
    for (const gesture of GESTURES) baseline[gesture] = await run(baselinePage, gesture);
    await baselinePage.close();
    const rows: GestureRow[] = [];
    const scenes: [string, string][] = [['default', ''], ['stress (400 points, N = 6, M = 3)', stressHash()]];
    for (const [scene, hash] of scenes) {
      for (const gesture of GESTURES) {
        const page = await open(browser, `http://127.0.0.1:${port}${BASE}${hash}`, curveDrawn);
        const { durations, longTasks } = await run(page, gesture);
        await page.close();
        const baselineP95 = quantile(baseline[gesture].durations, 0.95);
        const p95 = quantile(durations, 0.95);
        rows.push({ scene, gesture, samples: durations.length, p50: quantile(durations, 0.5), p95, longTasks, baselineP95, ratio: p95 / baselineP95 });
      }
    }
    rows.push(...GESTURES.map((gesture) => ({
      scene: 'baseline page', gesture, samples: baseline[gesture].durations.length,
      p50: quantile(baseline[gesture].durations, 0.5), p95: quantile(baseline[gesture].durations, 0.95),
      longTasks: baseline[gesture].longTasks, baselineP95: quantile(baseline[gesture].durations, 0.95), ratio: 1,
    })));
    return rows;
  } finally {
    await browser.close();
    app.kill();
    bare.kill();
  }
}
