import type { BrowserResults, GestureRow } from './browser';
import type { BundleRow, LibraryRow } from './bundle';
import type { KernelRow } from './kernel';
import type { LighthouseRow } from './lighthouse';
import type { LoadRow } from './load';
import type { ThrottledRow } from './throttled';
import type { PhiRow } from './phi';

/** What bench/run.ts writes to bench/results.json. */
export interface BenchResults {
  readonly date: string;
  readonly commit: string;
  readonly machine: { readonly nproc: number; readonly cpu: string; readonly node: string };
  /** The 1-minute load average when the run began and when it ended. */
  readonly load?: { readonly start: number; readonly end: number };
  readonly kernel: readonly KernelRow[];
  readonly phi: readonly PhiRow[];
  readonly browser: BrowserResults | null;
  /** The gestures with the CPU throttled 4 ×, the load's long tasks and Lighthouse: absent from runs before they were measured. */
  readonly throttled?: readonly ThrottledRow[];
  readonly pageLoad?: readonly LoadRow[];
  readonly lighthouse?: LighthouseRow | null;
  /** library: the package's tree-shaken imports, absent from runs before they were measured. */
  readonly bundle: { readonly files: readonly BundleRow[]; readonly initialGzipBytes: number; readonly library?: readonly LibraryRow[] };
}

/** The block of README.md that `npx tsx bench/readme.ts` rewrites. */
export const README_START = '<!-- speed:start (written by `npx tsx bench/readme.ts` from bench/results.json) -->';
export const README_END = '<!-- speed:end -->';

const fig = (x: number, digits = 3) => String(Number(x.toPrecision(digits)));
const ms = (x: number) => (x >= 10 ? x.toFixed(1) : x.toFixed(2)).replace(/\.?0+$/, '');
const ratios = (rows: readonly KernelRow[], pick: (row: KernelRow) => number) => rows.map((row) => fig(pick(row), 2)).join(', ');
const STRESS = 'stress (400 points, N = 6, M = 3)';

function latencyRows(gestures: readonly GestureRow[]): string[] {
  const bare = new Map(gestures.filter((r) => r.scene === 'baseline page').map((r) => [r.gesture, r]));
  const at = (scene: string, gesture: string) => gestures.find((r) => r.scene === scene && r.gesture === gesture);
  const cell = (row: GestureRow | undefined) => (row === undefined ? '—' : `${ms(row.p50)} / ${ms(row.p95)} (${fig(row.ratio, 2)} ×, ${row.framesWaitedP90}, ${row.longTasks})`);
  return [...bare.values()].map((b) => `| ${b.gesture} | ${ms(b.p50)} / ${ms(b.p95)} | ${cell(at('default', b.gesture))} | ${cell(at(STRESS, b.gesture))} |`);
}

function throttledRows(rows: readonly ThrottledRow[]): string[] {
  const at = (gesture: string, scene: string) => rows.find((r) => r.gesture === gesture && r.scene === scene);
  const cell = (row: ThrottledRow | undefined) => (row === undefined ? '—' : `${ms(row.p95)} (${fig(row.ratio, 2)} ×, ${row.longTasks} in ${row.samples})`);
  return rows.filter((r) => r.scene === 'baseline page').map((b) => `| ${b.gesture} | ${ms(b.p95)} | ${cell(at(b.gesture, 'default'))} | ${cell(at(b.gesture, STRESS))} |`);
}

function loadLines(results: BenchResults): string[] {
  const lines: string[] = [];
  for (const row of results.pageLoad ?? []) {
    const scene = row.scene === 'default' ? 'default scene' : '400 points';
    lines.push(`| long tasks while the page loads, desktop, ${scene}, median (most) of ${row.loads} loads: by the clock / over 50 ms of CPU (longest task's CPU); the curve drawn at | ${row.longTasksMedian} (${row.longTasksMax}) / ${row.cpuLongTasksMedian} (${row.cpuLongTasksMax}) (${ms(row.longestCpuMs)} ms); ${Math.round(row.curveMs)} ms | 0 |`);
  }
  const lh = results.lighthouse;
  if (lh) {
    lines.push(`| Lighthouse mobile profile, served with gzip, median of ${lh.runs}: performance; Total Blocking Time | ${Math.round(lh.performance)}; ${Math.round(lh.totalBlockingTimeMs)} ms | ≥ 98; ≤ 50 ms |`);
    lines.push(`| the same: First Contentful Paint; Largest Contentful Paint (${lh.largestPaintElement}) | ${(lh.firstContentfulPaintMs / 1000).toFixed(2)} s; ${(lh.largestContentfulPaintMs / 1000).toFixed(2)} s | curve ≤ 1.5 s |`);
  }
  return lines;
}

/** The README's speed section, in Markdown, from one run's results. */
export function speedTable(results: BenchResults): string {
  const { kernel, phi, browser, bundle, machine } = results;
  const load = results.load ? `, load average ${fig(results.load.start, 2)} at the start and ${fig(results.load.end, 2)} at the end` : '';
  const lines = [
    `Measured on ${results.date.slice(0, 10)} at commit \`${results.commit}\` by one \`npm run bench\`: ${machine.nproc} cores (${machine.cpu}), Node ${machine.node.replace(/^v/, '')}, Debian Chromium headless with \`--disable-gpu\`${load}. Every ratio is taken within the run.`,
    '',
    '| what | measured | target |',
    '| --- | --- | --- |',
  ];
  if (kernel.length > 0) {
    lines.push(`| \`subdivideOnce\`, closed, 2^16 points, into a reused \`out\`: output rate ÷ \`Float64Array.set\` rate (${kernel.map((r) => r.mask).join(', ')}) | ${ratios(kernel, (r) => r.reuseRatio)} | ≥ 0.45, ≥ 0.45, ≥ 0.25 |`);
    lines.push(`| the same with a fresh output array each call | ${ratios(kernel, (r) => r.ratio)} | |`);
  }
  if (phi.length > 0) {
    const cells = phi.map((r) => `${fig(r.ratio, 2)} × (${ms(r.phiMs)} ms)`).join(', ');
    lines.push(`| \`refinableValues(mask, level, { out })\` ÷ a copy of its output (${phi.map((r) => `${r.mask} level ${r.level}`).join(', ')}) | ${cells} | ≤ 5 × |`);
  }
  if (browser !== null) {
    const { trace, session } = browser;
    if (trace) lines.push(`| probe against a trace, ${trace.inputs} arrow-key presses on h: median probe / trace (keydown to swap) | ${ms(trace.probeMedian)} / ${ms(trace.traceMedian)} ms | agree |`);
    if (session) lines.push(`| long tasks in a seeded ${session.actions}-action random session: by the clock / over 50 ms of CPU (longest task's CPU) | ${session.longTasks} / ${session.cpuLongTasks} (${ms(session.maxTaskCpuMs)} ms) | 0 |`);
    // Results written before the load was counted apart have no such figure.
    if (session?.loadLongTasks !== undefined) lines.push(`| long tasks by the clock while the page loaded, before the session's first action | ${session.loadLongTasks} | |`);
  }
  lines.push(...loadLines(results));
  if (bundle.files.length > 0) lines.push(`| initial JavaScript, gzip | ${(bundle.initialGzipBytes / 1024).toFixed(1)} KiB | ≤ 100 KB |`);
  if (browser !== null) {
    lines.push(
      '',
      'Input to the next animation frame after the draw, isolated inputs, ms: p50 / p95, and for the app (p95 ÷ the bare page\'s p95, frames waited p90, long tasks). Targets: p95 ≤ 25 ms and ≤ 1.25 × the bare page, frames waited p90 = 0, no long task.',
      '',
      `| gesture | bare page | default scene | 400 points, N = 6, M = 3 |`,
      '| --- | --- | --- | --- |',
      ...latencyRows(browser.gestures),
    );
  }
  if (results.throttled && results.throttled.length > 0) {
    lines.push(
      '',
      'The same with the CPU throttled 4 × (Chromium\'s `Emulation.setCPUThrottlingRate`, as on a phone), the bare page and the app in turn in each of two rounds, each round 80 moves or presses on h, 40 presses on N and 24 scheme switches: p95 ms, and for the app (p95 ÷ the bare page\'s p95, long tasks among the inputs measured). Targets: ≤ 1.25 × the bare page, no long task.',
      '',
      '| gesture | bare page | default scene | 400 points, N = 6, M = 3 |',
      '| --- | --- | --- | --- |',
      ...throttledRows(results.throttled),
    );
  }
  return lines.join('\n');
}
