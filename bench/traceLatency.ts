import { readFileSync, rmSync } from 'node:fs';
import type { Browser, Page } from '@playwright/test';
import { median } from './timing';

interface TraceEvent {
  readonly name: string;
  readonly ph: string;
  readonly ts: number;
  readonly pid: number;
  readonly tid: number;
  readonly dur?: number;
  readonly args?: { readonly name?: string; readonly data?: { readonly type?: string } };
}

export interface TraceComparison {
  readonly inputs: number;
  /** Medians, ms: the probe's figure (event to the next animation frame after the draw) and the trace's (the dispatch of the keydown to the swap of the frame that shows it). */
  readonly probeMedian: number;
  readonly traceMedian: number;
  /** Median of probe − trace over the inputs that both measured. */
  readonly medianDifference: number;
}

const CATEGORIES = ['devtools.timeline', 'disabled-by-default-devtools.timeline', 'disabled-by-default-devtools.timeline.frame', 'blink.user_timing', 'benchmark', 'cc', 'viz'];

/**
 * For each keydown on the renderer's main thread: the first 'ripplet:drawn' mark after it (the probe's draw),
 * the main thread's Commit after that mark, and the first Swap after the Commit: the frame that shows the
 * result. Returns the times from the keydown's dispatch to that swap, in ms.
 */
export function traceLatencies(events: readonly TraceEvent[]): number[] {
  const main = new Set(events.filter((e) => e.name === 'thread_name' && e.args?.name === 'CrRendererMain').map((e) => `${e.pid}:${e.tid}`));
  const onMain = (e: TraceEvent) => main.has(`${e.pid}:${e.tid}`);
  const sorted = [...events].sort((a, b) => a.ts - b.ts);
  const keydowns = sorted.filter((e) => e.name === 'EventDispatch' && e.args?.data?.type === 'keydown' && onMain(e));
  const marks = sorted.filter((e) => e.name === 'ripplet:drawn');
  const commits = sorted.filter((e) => e.name === 'Commit' && e.ph === 'X' && onMain(e));
  const swaps = sorted.filter((e) => e.name === 'Swap');
  const after = (list: readonly TraceEvent[], ts: number) => list.find((e) => e.ts > ts);
  const latencies: number[] = [];
  for (const key of keydowns) {
    const mark = after(marks, key.ts);
    const commit = mark && after(commits, mark.ts);
    const swap = commit && after(swaps, commit.ts);
    if (swap) latencies.push((swap.ts - key.ts) / 1000);
  }
  return latencies;
}

/**
 * An arrow-key sweep of h on an open app page, traced: the probe's figures beside the trace's for the same
 * inputs, so that the probe is seen to measure what the screen shows.
 */
export async function compareWithTrace(browser: Browser, page: Page, presses = 60): Promise<TraceComparison> {
  const path = `bench/.trace-${process.pid}.json`;
  await page.getByRole('slider', { name: 'h', exact: true }).focus();
  await page.evaluate(() => performance.clearMeasures('ripplet:input-to-paint'));
  await browser.startTracing(page, { path, categories: CATEGORIES });
  const probe: number[] = [];
  for (let i = 0; i < presses; i++) {
    await page.keyboard.press(i % 20 < 10 ? 'ArrowRight' : 'ArrowLeft');
    // Isolated inputs: the next press comes once this one has been drawn and measured.
    for (let f = 0; f < 3; f++) await page.evaluate(() => new Promise<void>((resolve) => requestAnimationFrame(() => resolve())));
    const measured = await page.evaluate(() => {
      const found = performance.getEntriesByName('ripplet:input-to-paint').map((e) => e.duration);
      performance.clearMeasures('ripplet:input-to-paint');
      return found;
    });
    if (measured.length > 0) probe.push(Math.max(...measured));
  }
  await browser.stopTracing();
  const trace = JSON.parse(readFileSync(path, 'utf8')) as { traceEvents: TraceEvent[] };
  rmSync(path);
  const traced = traceLatencies(trace.traceEvents);
  const both = Math.min(probe.length, traced.length);
  const differences = Array.from({ length: both }, (_, i) => probe[i]! - traced[i]!);
  return {
    inputs: both,
    probeMedian: median(probe),
    traceMedian: median(traced),
    medianDifference: both > 0 ? median(differences) : Number.NaN,
  };
}
