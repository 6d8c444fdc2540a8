// `npm run bench`: kernel and φ speed in this process, then the built app in Chromium, then the bundle size.
// Prints one table per part and writes bench/results.json.
// `tsx bench/run.ts --only kernel,phi` runs just the named parts (kernel, phi, browser, throttled, load,
// lighthouse, bundle) and
// leaves results.json alone, since a partial run would overwrite the other parts' figures.
// `--gestures "N by keys,scheme switch"` runs just those browser gestures (both scenes and the bare page),
// without the trace and the session; it too leaves results.json alone.
import { execSync } from 'node:child_process';
import { cpus, loadavg } from 'node:os';
import { writeFileSync } from 'node:fs';
import type { BrowserResults } from './browser';
import type { LighthouseRow } from './lighthouse';
import type { LoadRow } from './load';
import type { ThrottledRow } from './throttled';
import { GESTURES, type Gesture } from './gestures';
import { bundleBench, libraryBench, type BundleRow, type LibraryRow } from './bundle';
import { kernelBench, type KernelRow } from './kernel';
import { phiBench, type PhiRow } from './phi';
import { speedTable, type BenchResults } from './readmeTable';

const round = (x: number, digits = 3) => Number(x.toPrecision(digits));

const machine = { nproc: cpus().length, cpu: cpus()[0]?.model ?? 'unknown', node: process.version };
const loadAtStart = loadavg()[0]!;
const commit = execSync('git rev-parse --short HEAD').toString().trim();
const PARTS = ['kernel', 'phi', 'browser', 'throttled', 'load', 'lighthouse', 'bundle'] as const;
const onlyAt = process.argv.indexOf('--only');
const only: readonly string[] = onlyAt < 0 ? PARTS : (process.argv[onlyAt + 1] ?? '').split(',');
for (const part of only) {
  if (!(PARTS as readonly string[]).includes(part)) throw new RangeError(`--only takes a comma-separated list of ${PARTS.join(', ')}; got "${part}".`);
}
const gesturesAt = process.argv.indexOf('--gestures');
const gestures = gesturesAt < 0 ? GESTURES : (process.argv[gesturesAt + 1] ?? '').split(',').map((name) => name.trim()) as Gesture[];
for (const gesture of gestures) {
  if (!GESTURES.includes(gesture)) throw new RangeError(`--gestures takes a comma-separated list of ${GESTURES.join(', ')}; got "${gesture}".`);
}
const runs = (part: (typeof PARTS)[number]) => only.includes(part);

let kernel: KernelRow[] = [];
if (runs('kernel')) {
  console.log('1. Kernel: one closed subdivision step on 2^16 points, output doubles per second');
  console.log('   "into out (reused)" passes a reused output array: subdivideOnce(points, mask, { closed: true, out })');
  kernel = kernelBench();
  console.table(kernel.map((r) => ({
    mask: r.mask,
    'subdivide (fresh)': round(r.subdivideDoublesPerSecond),
    'into out (reused)': round(r.reuseDoublesPerSecond),
    'copy (set)': round(r.copyDoublesPerSecond),
    'fresh / copy': round(r.ratio),
    'reused / copy': round(r.reuseRatio),
  })));
}

let phi: PhiRow[] = [];
if (runs('phi')) {
  console.log('2. φ: refinableValues time against a copy of its output; "into out" reuses the arrays, as the worker does');
  phi = phiBench();
  console.table(phi.map((r) => ({
    mask: r.mask, level: r.level, doubles: r.outputDoubles, 'into out ms': round(r.phiMs), 'fresh ms': round(r.freshMs), 'copy ms': round(r.copyMs),
    'into out / copy': round(r.ratio), 'fresh / copy': round(r.freshRatio),
  })));
}

let browser: BrowserResults | null = null;
if (runs('browser')) {
  console.log('3. Browser: input-to-paint (ms) of isolated inputs, from the event to the next animation frame after the draw');
  // Imported only now: Playwright's modules would enlarge this process's heap while the kernels are timed.
  const { browserBench } = await import('./browser');
  browser = await browserBench(gestures);
  console.table(browser.gestures.map((r) => ({
    scene: r.scene, gesture: r.gesture, samples: r.samples, p50: round(r.p50), p95: round(r.p95), 'frames waited p90': r.framesWaitedP90,
    'long tasks': r.longTasks, 'p95 / baseline p95': round(r.ratio),
  })));
  const { trace, session } = browser;
  if (trace) console.log(`   probe against a trace, ${trace.inputs} arrow-key presses on h: median probe ${round(trace.probeMedian)} ms, median trace (keydown to swap) ${round(trace.traceMedian)} ms, median difference ${round(trace.medianDifference)} ms`);
  if (session) console.log(`   random session, seed ${session.seed}, ${session.actions} actions: ${session.longTasks} long tasks by the clock ${JSON.stringify(session.longTaskActions)}, ${session.cpuLongTasks} over 50 ms of CPU (longest task ${round(session.maxTaskCpuMs)} ms of CPU); ${session.loadLongTasks} while the page loaded, before the first action`);
}

let throttled: ThrottledRow[] = [];
let pageLoad: LoadRow[] = [];
if (runs('throttled') || runs('load')) {
  const { startPages, scenes } = await import('./browser');
  const pages = await startPages();
  try {
    if (runs('load')) {
      console.log('3b. Load: long tasks (> 50 ms) from the first script to a second after the curve is drawn, desktop, no throttle');
      const { loadBench } = await import('./load');
      pageLoad = await loadBench(pages.browser, scenes(pages));
      console.table(pageLoad.map((r) => ({ scene: r.scene, loads: r.loads, 'long tasks (median)': r.longTasksMedian, 'long tasks (most)': r.longTasksMax, 'longest ms': round(r.longestMs),
        'over 50 ms CPU (median)': r.cpuLongTasksMedian, 'over 50 ms CPU (most)': r.cpuLongTasksMax, 'longest CPU ms': round(r.longestCpuMs), 'curve drawn at ms': round(r.curveMs),
      })));
    }
    if (runs('throttled')) {
      const { CPU_RATE, throttledBench } = await import('./throttled');
      console.log(`3c. Phone CPU: input-to-paint (ms) with the CPU throttled ${CPU_RATE} ×, the bare page and the app in turn`);
      throttled = await throttledBench(pages.browser, pages.bareUrl, scenes(pages), gestures);
      console.table(throttled.map((r) => ({ gesture: r.gesture, scene: r.scene, samples: r.samples, p95: round(r.p95), 'bare p95': round(r.bareP95), 'p95 / bare': round(r.ratio), 'long tasks': r.longTasks })));
    }
  } finally {
    await pages.close();
  }
}

let lighthouse: LighthouseRow | null = null;
if (runs('lighthouse')) {
  console.log('3d. Lighthouse, mobile profile, the built app served with gzip');
  const { lighthouseBench } = await import('./lighthouse');
  lighthouse = await lighthouseBench(process.env.RIPPLET_DIST ?? 'dist', Number(process.env.RIPPLET_BENCH_PORT ?? 4391) + 2);
  console.table([lighthouse]);
}

let bundle: BundleRow[] = [];
let initialGzip = 0;
let library: LibraryRow[] = [];
if (runs('bundle')) {
  console.log('4. Bundle: gzipped JavaScript');
  bundle = bundleBench();
  initialGzip = bundle.filter((r) => r.role === 'initial').reduce((sum, r) => sum + r.gzipBytes, 0);
  console.table(bundle);
  console.log(`initial JavaScript: ${(initialGzip / 1024).toFixed(1)} KiB gzip`);
  library = await libraryBench();
  console.table(library);
}

const results: BenchResults = {
  date: new Date().toISOString(), commit, machine, load: { start: loadAtStart, end: loadavg()[0]! },
  kernel, phi, browser, throttled, pageLoad, lighthouse, bundle: { files: bundle, initialGzipBytes: initialGzip, library },
};
console.log(`\nREADME speed section (npx tsx bench/readme.ts writes it from bench/results.json):\n\n${speedTable(results)}\n`);
if (only === PARTS && gestures === GESTURES) {
  writeFileSync('bench/results.json', `${JSON.stringify(results, null, 2)}\n`);
  console.log('wrote bench/results.json');
} else {
  console.log(`partial run (--only ${only.join(',')} --gestures ${gestures.join(',')}, commit ${commit}, ${machine.nproc} cores, Node ${machine.node}): bench/results.json left as it was`);
}
