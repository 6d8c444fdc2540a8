import type { Browser, Page } from '@playwright/test';

// Installed before any page script: long tasks are counted from the first one, and the time the limit curve
// first has points is kept (bench/load.ts).
export const LONG_TASKS = `
  window.__longTasks = [];
  new PerformanceObserver((list) => { for (const e of list.getEntries()) window.__longTasks.push(e.duration); })
    .observe({ type: 'longtask', buffered: true });
  new MutationObserver((_, observer) => {
    if (!document.querySelector('svg[aria-label="Curve editor"] path.curve[d^="M"]')) return;
    window.__curveAt = performance.now();
    observer.disconnect();
  }).observe(document, { subtree: true, childList: true, attributes: true, attributeFilter: ['d'] });
`;

/** `scripts` run before the page's own, after LONG_TASKS (the throttled run adds probe.ts's PROBE). */
export async function openPage(browser: Browser, url: string, ready: (page: Page) => Promise<void>, scripts: readonly string[] = []): Promise<Page> {
  // No service worker: its precaching after load would compete with the measured frames.
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 }, serviceWorkers: 'block' });
  await page.addInitScript(LONG_TASKS);
  for (const script of scripts) await page.addInitScript(script);
  await page.goto(url);
  await ready(page);
  await page.waitForTimeout(500);
  return page;
}

export const curveDrawn = (page: Page) => page.waitForSelector('svg[aria-label="Curve editor"] path.curve[d^="M"]').then(() => undefined);
