import type { Browser, Page } from '@playwright/test';
import { runGesture, type Gesture, type GestureRun } from './gestures';
import { curveDrawn, openPage } from './pages';
import { PROBE } from './probe';
import { quantile } from './timing';

/** Chromium's CPU slowdown for the phone run: a mid-range phone's main thread against a desktop's. */
export const CPU_RATE = 4;
/** The share of each gesture's inputs the throttled run sends: 80 of the 200 moves, so that it ends in minutes. */
const SCALE = 0.4;
/** Rounds of bare page, default scene and 400 points, one after the other, pooled. */
const ROUNDS = 2;

export interface ThrottledRow {
  readonly gesture: Gesture;
  readonly scene: string;
  readonly samples: number;
  readonly p95: number;
  readonly bareP95: number;
  /** p95 over the bare page's p95, both throttled, in the same rounds: the issue asks for at most 1.25. */
  readonly ratio: number;
  /** Long tasks (> 50 ms) during the gesture, over all rounds (among `samples` inputs). */
  readonly longTasks: number;
}

export interface ThrottledScene {
  readonly name: string;
  readonly url: string;
}

/** Opens the page, throttles its CPU once it has drawn, runs the gesture and lifts the throttle. */
async function throttledRun(browser: Browser, url: string, ready: (page: Page) => Promise<void>, gesture: Gesture): Promise<GestureRun> {
  const page = await openPage(browser, url, ready, [PROBE]);
  const cdp = await page.context().newCDPSession(page);
  try {
    await cdp.send('Emulation.setCPUThrottlingRate', { rate: CPU_RATE });
    // Timed by the page-blind probe, alike on both pages: neither page's own clock is trusted.
    return await runGesture(page, gesture, SCALE, 'probe');
  } finally {
    await cdp.send('Emulation.setCPUThrottlingRate', { rate: 1 });
    await page.close();
  }
}

/**
 * Every gesture with the CPU throttled CPU_RATE times, on the bare page and the app's scenes in turn, round
 * after round, so that a busy machine slows each side alike; the p95 of each side is over its pooled rounds.
 */
export async function throttledBench(browser: Browser, bareUrl: string, scenes: readonly ThrottledScene[], gestures: readonly Gesture[]): Promise<ThrottledRow[]> {
  const rows: ThrottledRow[] = [];
  for (const gesture of gestures) {
    const runs = new Map<string, GestureRun[]>();
    const add = (name: string, run: GestureRun) => runs.set(name, [...(runs.get(name) ?? []), run]);
    for (let round = 0; round < ROUNDS; round++) {
      add('bare', await throttledRun(browser, bareUrl, async () => undefined, gesture));
      for (const scene of scenes) add(scene.name, await throttledRun(browser, scene.url, curveDrawn, gesture));
    }
    const p95 = (name: string) => quantile((runs.get(name) ?? []).flatMap((run) => run.steps.map((step) => step.ms)), 0.95);
    const bareP95 = p95('bare');
    for (const name of ['bare', ...scenes.map((scene) => scene.name)]) {
      const done = runs.get(name) ?? [];
      const samples = done.reduce((sum, run) => sum + run.steps.length, 0);
      rows.push({
        gesture, scene: name === 'bare' ? 'baseline page' : name, samples, p95: p95(name), bareP95, ratio: p95(name) / bareP95,
        longTasks: done.reduce((sum, run) => sum + run.longTasks, 0),
      });
    }
  }
  return rows;
}
