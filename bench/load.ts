import type { Browser } from '@playwright/test';
import { curveDrawn, openPage } from './pages';
import { median } from './timing';

export interface LoadRow {
  readonly scene: string;
  readonly loads: number;
  /** Long tasks (> 50 ms) from the first script to a second after the curve was drawn, per load: the median and the most. */
  readonly longTasksMedian: number;
  readonly longTasksMax: number;
  /** The longest task seen in any load, ms (0 when none passed 50 ms). */
  readonly longestMs: number;
  /** When the limit curve's path first had points, ms from the navigation's start: the median. */
  readonly curveMs: number;
}

const LOADS = 5;
const SETTLE_MS = 1000;

/** Opens each scene LOADS times on the desktop (no throttle) and counts the long tasks of loading it. */
export async function loadBench(browser: Browser, scenes: readonly { name: string; url: string }[]): Promise<LoadRow[]> {
  const rows: LoadRow[] = [];
  for (const { name, url } of scenes) {
    const counts: number[] = [];
    const curves: number[] = [];
    let longestMs = 0;
    for (let i = 0; i < LOADS; i++) {
      const page = await openPage(browser, url, curveDrawn);
      // openPage waits for the curve; the first curve's time is read from the page's own clock.
      const curveAt = await page.evaluate(() => (window as unknown as { __curveAt?: number }).__curveAt ?? Number.NaN);
      await page.waitForTimeout(SETTLE_MS);
      const tasks = await page.evaluate(() => (window as unknown as { __longTasks: number[] }).__longTasks.filter((ms) => ms > 50));
      counts.push(tasks.length);
      curves.push(curveAt);
      longestMs = Math.max(longestMs, ...tasks);
      await page.close();
    }
    rows.push({ scene: name, loads: LOADS, longTasksMedian: median(counts), longTasksMax: Math.max(...counts), longestMs, curveMs: median(curves) });
  }
  return rows;
}
