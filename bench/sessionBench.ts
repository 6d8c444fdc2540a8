import { readFileSync, rmSync } from 'node:fs';
import type { Browser } from '@playwright/test';
import { curveDrawn, openPage } from './pages';
import { randomSession } from './session';

export interface SessionRow {
  readonly seed: number;
  readonly actions: number;
  /** Long tasks (> 50 ms) by the clock, as PerformanceObserver reports them, with the action each followed. */
  readonly longTasks: number;
  readonly longTaskActions: Readonly<Record<string, number>>;
  /** Tasks of the page's main thread that used over 50 ms of CPU (from a trace): what the app itself costs, apart from a busy machine. */
  readonly cpuLongTasks: number;
  /** The longest task in CPU time, ms. */
  readonly maxTaskCpuMs: number;
  /** Long tasks by the clock while the page loaded, before the first action (not in `longTasks`). */
  readonly loadLongTasks: number;
}

export interface TraceEvent {
  readonly name: string;
  readonly ph: string;
  readonly pid: number;
  readonly tid: number;
  readonly tdur?: number;
  readonly args?: { readonly name?: string; readonly data?: { readonly url?: string } };
}

const SEED = 20240611;
const CHUNK = 250;

/**
 * The CPU time of every task of the page's main thread in a trace, ms. A trace holds every renderer of the browser,
 * its own pages' too (a WebUI page's tasks of over 100 ms were once counted as the app's): the page's is the one whose
 * events name the app's scripts most.
 */
export function taskCpuMs(events: readonly TraceEvent[], scripts = '/assets/'): number[] {
  const named = new Map<number, number>();
  for (const e of events) if (e.args?.data?.url?.includes(scripts)) named.set(e.pid, (named.get(e.pid) ?? 0) + 1);
  const page = [...named].sort((a, b) => b[1] - a[1])[0]?.[0];
  const main = new Set(
    events.filter((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain' && (page === undefined || e.pid === page)).map((e) => `${e.pid}:${e.tid}`),
  );
  return events.filter((e) => e.name === 'RunTask' && e.ph === 'X' && main.has(`${e.pid}:${e.tid}`)).map((e) => (e.tdur ?? 0) / 1000);
}

/**
 * A seeded random session of RIPPLET_BENCH_SESSION actions (default 3000) on the default scene, traced in
 * chunks of 250 actions so that the trace stays small.
 */
export async function sessionBench(browser: Browser, url: string): Promise<SessionRow> {
  const actions = Number(process.env.RIPPLET_BENCH_SESSION ?? 3000);
  const page = await openPage(browser, url, curveDrawn);
  // The session starts once the page has settled: the long tasks of loading it are counted apart.
  await page.waitForTimeout(1000);
  const loadLongTasks = await page.evaluate(() => {
    const w = window as unknown as { __longTasks: number[] };
    const found = w.__longTasks.filter((ms) => ms > 50).length;
    w.__longTasks = [];
    return found;
  });
  const path = `bench/.session-${process.pid}.json`;
  const byAction: Record<string, number> = {};
  let longTasks = 0;
  let cpuLongTasks = 0;
  let maxTaskCpuMs = 0;
  try {
    for (let done = 0, chunk = 0; done < actions; done += CHUNK, chunk++) {
      await browser.startTracing(page, { path, categories: ['disabled-by-default-devtools.timeline', 'devtools.timeline'] });
      const result = await randomSession(page, SEED + chunk, Math.min(CHUNK, actions - done));
      await browser.stopTracing();
      const cpu = taskCpuMs((JSON.parse(readFileSync(path, 'utf8')) as { traceEvents: TraceEvent[] }).traceEvents);
      cpuLongTasks += cpu.filter((ms) => ms > 50).length;
      maxTaskCpuMs = Math.max(maxTaskCpuMs, ...cpu);
      longTasks += result.longTasks.length;
      for (const { after } of result.longTasks) byAction[after] = (byAction[after] ?? 0) + 1;
    }
  } finally {
    rmSync(path, { force: true });
    await page.close();
  }
  return { seed: SEED, actions, longTasks, longTaskActions: byAction, cpuLongTasks, maxTaskCpuMs, loadLongTasks };
}
