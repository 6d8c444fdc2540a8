// Lighthouse's mobile profile (its default: a Moto G Power's screen, simulated slow 4G and a 4 × slower CPU)
// on the built app, served compressed as a real host serves it. Bench only: never part of npm test.
import { spawn, type ChildProcess } from 'node:child_process';
import { chromium } from '@playwright/test';
import lighthouse from 'lighthouse';
import { median } from './timing';

export interface LighthouseRow {
  readonly runs: number;
  /** The medians of the runs: score 0–100, the rest in ms (CLS unitless). */
  readonly performance: number;
  readonly totalBlockingTimeMs: number;
  readonly firstContentfulPaintMs: number;
  readonly largestContentfulPaintMs: number;
  readonly speedIndexMs: number;
  readonly cumulativeLayoutShift: number;
  /** What the largest paint was, in the median run: the curve editor, or something else. */
  readonly largestPaintElement: string;
}

const RUNS = 3;
const BASE = '/some/sub/path/ripplet/';
const FLAGS = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update', '--no-first-run', '--disable-sync'];

function serveCompressed(root: string, port: number): Promise<ChildProcess> {
  const child = spawn(process.execPath, ['scripts/serve.mjs', '--port', String(port), '--root', root, '--base', BASE, '--gzip'], { stdio: ['ignore', 'pipe', 'inherit'] });
  return new Promise((resolve, reject) => {
    child.once('error', reject);
    child.stdout!.once('data', () => resolve(child));
  });
}

/** RUNS Lighthouse runs of the mobile profile on `root` (a built folder), each in a fresh Chromium; `port` and the next one are taken. */
export async function lighthouseBench(root: string, port: number): Promise<LighthouseRow> {
  const server = await serveCompressed(root, port);
  const runs: { score: number; tbt: number; fcp: number; lcp: number; si: number; cls: number; element: string }[] = [];
  try {
    for (let i = 0; i < RUNS; i++) {
      // Lighthouse drives the browser through its debugging port, in a tab of its own.
      const chrome = await chromium.launch({ executablePath: process.env.CHROMIUM_PATH || '/usr/bin/chromium', args: [...FLAGS, `--remote-debugging-port=${port + 1}`] });
      try {
        const result = await lighthouse(`http://127.0.0.1:${port}${BASE}`, { port: port + 1, onlyCategories: ['performance'], output: 'json', logLevel: 'error' });
        if (!result) throw new Error('Lighthouse returned no result.');
        const { audits, categories, runtimeError } = result.lhr;
        if (runtimeError) throw new Error(`Lighthouse: ${runtimeError.message}`);
        const value = (id: string) => audits[id]?.numericValue ?? Number.NaN;
        const items = (audits['largest-contentful-paint-element']?.details as { items?: { items?: { node?: { selector?: string; nodeLabel?: string } }[] }[] } | undefined)?.items;
        const node = items?.[0]?.items?.[0]?.node;
        runs.push({
          score: 100 * (categories.performance?.score ?? Number.NaN), tbt: value('total-blocking-time'), fcp: value('first-contentful-paint'),
          lcp: value('largest-contentful-paint'), si: value('speed-index'), cls: value('cumulative-layout-shift'), element: node?.nodeLabel ?? node?.selector ?? 'unknown',
        });
      } finally {
        await chrome.close();
      }
    }
  } finally {
    server.kill();
  }
  const mid = [...runs].sort((a, b) => a.score - b.score)[runs.length >> 1]!;
  return {
    runs: runs.length, performance: median(runs.map((r) => r.score)), totalBlockingTimeMs: median(runs.map((r) => r.tbt)),
    firstContentfulPaintMs: median(runs.map((r) => r.fcp)), largestContentfulPaintMs: median(runs.map((r) => r.lcp)),
    speedIndexMs: median(runs.map((r) => r.si)), cumulativeLayoutShift: median(runs.map((r) => r.cls)), largestPaintElement: mid.element,
  };
}
