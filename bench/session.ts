import type { Page } from '@playwright/test';
import { chooseStep, mulberry32, SESSION_STEPS } from '../tests/e2e/sessionSteps';

export interface SessionResult {
  readonly actions: number;
  /** Tasks over 50 ms on the page's main thread, and the action that each followed. */
  readonly longTasks: readonly { readonly after: string; readonly ms: number }[];
}

/**
 * `actions` seeded random edits on an open app page (the end-to-end test's edits, tests/e2e/sessionSteps.ts), as
 * fast as Playwright sends them, with the long tasks (a PerformanceObserver installed before load puts them in
 * window.__longTasks) attributed to the action that ran before each. A step that times out (a point off screen)
 * is skipped.
 */
export async function randomSession(page: Page, seed: number, actions: number): Promise<SessionResult> {
  const random = mulberry32(seed);
  const longTasks: { after: string; ms: number }[] = [];
  page.setDefaultTimeout(2000);
  for (let i = 0; i < actions; i++) {
    const step = chooseStep(random, SESSION_STEPS);
    await step.run(page, random, undefined).catch(() => undefined);
    const found = await page.evaluate(() => {
      const w = window as unknown as { __longTasks: number[] };
      const tasks = w.__longTasks.filter((ms) => ms > 50);
      w.__longTasks = [];
      return tasks;
    });
    for (const ms of found) longTasks.push({ after: step.name, ms });
  }
  return { actions, longTasks };
}
