import { readFileSync, rmSync } from 'node:fs';
import type { Browser } from '@playwright/test';
import { LONG_TASKS, curveDrawn } from './pages';
import { taskCpuMs, type TraceEvent } from './sessionBench';
import { median } from './timing';

export interface LoadRow {
  readonly scene: string;
  readonly loads: number;
  /** Long tasks (> 50 ms) from the first script to a second after the curve was drawn, per load: the median and the most. */
  readonly longTasksMedian: number;
  readonly longTasksMax: number;
  /** The longest task seen in any load, ms (0 when none passed 50 ms). */
  readonly longestMs: number;
  /**
   * Tasks of the page's main thread over 50 ms of CPU time (from a trace) per load, the median and the most, and
   * the longest task's CPU time: what loading costs the page itself, apart from a busy machine.
   */
  readonly cpuLongTasksMedian: number;
  readonly cpuLongTasksMax: number;
  readonly longestCpuMs: number;
  /** When the limit curve's path first had points, ms from the navigation's start: the median. */
  readonly curveMs: number;
}

const LOADS = 5;
const SETTLE_MS = 1000;

/** Opens each scene LOADS times on the desktop (no throttle), traced, and counts the long tasks of loading it. */
export async function loadBench(browser: Browser, scenes: readonly { name: string; url: string }[]): Promise<LoadRow[]> {
  const rows: LoadRow[] = [];
  for (const { name, url } of scenes) {
    const counts: number[] = [];
    const cpuCounts: number[] = [];
    const curves: number[] = [];
    let longestMs = 0;
    let longestCpuMs = 0;
    const path = `bench/.load-${process.pid}.json`;
    for (let i = 0; i < LOADS; i++) {
      const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, serviceWorkers: 'block' });
      await page.addInitScript(LONG_TASKS);
      try {
        await browser.startTracing(page, { path, categories: ['disabled-by-default-devtools.timeline', 'devtools.timeline'] });
        await page.goto(url);
        await curveDrawn(page);
        // The first curve's time is read from the page's own clock.
        const curveAt = await page.evaluate(() => (window as unknown as { __curveAt?: number }).__curveAt ?? Number.NaN);
        await page.waitForTimeout(SETTLE_MS);
        await browser.stopTracing();
        const tasks = await page.evaluate(() => (window as unknown as { __longTasks: number[] }).__longTasks.filter((ms) => ms > 50));
        const cpu = taskCpuMs((JSON.parse(readFileSync(path, 'utf8')) as { traceEvents: TraceEvent[] }).traceEvents);
        counts.push(tasks.length);
        cpuCounts.push(cpu.filter((ms) => ms > 50).length);
        curves.push(curveAt);
        longestMs = Math.max(longestMs, ...tasks);
        longestCpuMs = Math.max(longestCpuMs, ...cpu);
      } finally {
        rmSync(path, { force: true });
        await page.close();
      }
    }
    rows.push({
      scene: name, loads: LOADS, longTasksMedian: median(counts), longTasksMax: Math.max(...counts), longestMs,
      cpuLongTasksMedian: median(cpuCounts), cpuLongTasksMax: Math.max(...cpuCounts), longestCpuMs, curveMs: median(curves),
    });
  }
  return rows;
}
