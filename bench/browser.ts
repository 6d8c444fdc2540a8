import { spawn, type ChildProcess } from 'node:child_process';
import { chromium, type Browser } from '@playwright/test';
import { GESTURES, runGesture, type Gesture, type GestureRun } from './gestures';
import { curveDrawn, openPage } from './pages';
import { sessionBench, type SessionRow } from './sessionBench';
import { quantile } from './timing';
import { compareWithTrace, type TraceComparison } from './traceLatency';

export interface GestureRow {
  readonly scene: string;
  readonly gesture: Gesture;
  /** Input steps measured (one per step that reached the screen). */
  readonly samples: number;
  readonly p50: number;
  readonly p95: number;
  /** The 90th percentile of the animation frames an input waited for its result: 0 is drawn in the first frame. */
  readonly framesWaitedP90: number;
  readonly longTasks: number;
  readonly baselineP95: number;
  /** p95 over the bare page's p95 for the same gesture: the issue asks for at most 1.25. */
  readonly ratio: number;
}

export interface BrowserResults {
  readonly gestures: readonly GestureRow[];
  /** Left out when the run is filtered to some gestures. */
  readonly trace: TraceComparison | null;
  readonly session: SessionRow | null;
}

const BASE = '/some/sub/path/ripplet/';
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

function row(scene: string, gesture: Gesture, run: GestureRun, baseline: GestureRun): GestureRow {
  const ms = run.steps.map((s) => s.ms);
  const baselineP95 = quantile(baseline.steps.map((s) => s.ms), 0.95);
  const p95 = quantile(ms, 0.95);
  return {
    scene, gesture, samples: ms.length, p50: quantile(ms, 0.5), p95,
    framesWaitedP90: quantile(run.steps.map((s) => s.framesWaited), 0.9), longTasks: run.longTasks, baselineP95, ratio: p95 / baselineP95,
  };
}

/** The two servers and the browser that every browser part of the bench drives. */
export interface BenchPages {
  readonly browser: Browser;
  /** The built app's address with `hash` (a share link, or ''). */
  appUrl(hash: string): string;
  readonly bareUrl: string;
  close(): Promise<void>;
}

/**
 * Serves the built app and the bare page and launches Chromium. RIPPLET_DIST names the built app's folder
 * (default dist) and RIPPLET_BENCH_PORT the app's port (default 4391; the baseline page takes the next one),
 * so that several builds can be timed side by side.
 */
export async function startPages(): Promise<BenchPages> {
  const port = Number(process.env.RIPPLET_BENCH_PORT ?? 4391);
  if (!Number.isInteger(port) || port < 1024 || port > 65534) throw new RangeError(`RIPPLET_BENCH_PORT must be an integer in 1024..65534; got ${process.env.RIPPLET_BENCH_PORT}.`);
  const app = await serve(process.env.RIPPLET_DIST ?? 'dist', port);
  const bare = await serve('bench', port + 1);
  const browser = await chromium.launch({ executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium', args: ARGS });
  return {
    browser,
    appUrl: (hash) => `http://127.0.0.1:${port}${BASE}${hash}`,
    bareUrl: `http://127.0.0.1:${port + 1}${BASE}baseline.html`,
    async close() {
      await browser.close();
      app.kill();
      bare.kill();
    },
  };
}

/** The app's two scenes: the default one and the 400-point share link. */
export const scenes = (pages: BenchPages) => [
  { name: 'default', url: pages.appUrl('') },
  { name: STRESS_SCENE, url: pages.appUrl(stressHash()) },
];
export const STRESS_SCENE = 'stress (400 points, N = 6, M = 3)';

/**
 * Every gesture on the bare baseline page and on the built app in both scenes, in one browser; then, for one
 * arrow-key sweep, the probe beside a trace; then a seeded random session. `only` runs just those gestures,
 * without the trace and the session.
 */
export async function browserBench(only: readonly Gesture[] = GESTURES): Promise<BrowserResults> {
  const filtered = only.length < GESTURES.length;
  const pages = await startPages();
  const { browser, appUrl } = pages;
  try {
    const baseline = {} as Record<Gesture, GestureRun>;
    for (const gesture of only) {
      const page = await openPage(browser, pages.bareUrl, async () => undefined);
      baseline[gesture] = await runGesture(page, gesture);
      await page.close();
    }
    const gestures: GestureRow[] = [];
    for (const { name, url } of scenes(pages)) {
      for (const gesture of only) {
        const page = await openPage(browser, url, curveDrawn);
        gestures.push(row(name, gesture, await runGesture(page, gesture), baseline[gesture]));
        await page.close();
      }
    }
    gestures.push(...only.map((gesture) => row('baseline page', gesture, baseline[gesture], baseline[gesture])));
    if (filtered) return { gestures, trace: null, session: null };
    const tracePage = await openPage(browser, appUrl(''), curveDrawn);
    const trace = await compareWithTrace(browser, tracePage);
    await tracePage.close();
    const session = await sessionBench(browser, appUrl(''));
    return { gestures, trace, session };
  } finally {
    await pages.close();
  }
}
