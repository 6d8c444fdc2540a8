// `npm run bench`: kernel and φ speed in this process, then the built app in Chromium, then the bundle size.
// Prints one table per part and writes bench/results.json.
import { execSync } from 'node:child_process';
import { cpus } from 'node:os';
import { writeFileSync } from 'node:fs';
import { browserBench } from './browser';
import { bundleBench } from './bundle';
import { kernelBench } from './kernel';
import { phiBench } from './phi';

const round = (x: number, digits = 3) => Number(x.toPrecision(digits));

const machine = { nproc: cpus().length, cpu: cpus()[0]?.model ?? 'unknown', node: process.version };
const commit = execSync('git rev-parse --short HEAD').toString().trim();

console.log('1. Kernel: one closed subdivision step on 2^16 points, output doubles per second');
const kernel = kernelBench();
console.table(kernel.map((r) => ({
  mask: r.mask,
  'subdivide (fresh)': round(r.subdivideDoublesPerSecond),
  'into out (reused)': round(r.reuseDoublesPerSecond),
  'copy (set)': round(r.copyDoublesPerSecond),
  'fresh / copy': round(r.ratio),
  'reused / copy': round(r.reuseRatio),
})));

console.log('2. φ: refinableValues time against a copy of its output');
const phi = phiBench();
console.table(phi.map((r) => ({ mask: r.mask, level: r.level, doubles: r.outputDoubles, 'φ ms': round(r.phiMs), 'copy ms': round(r.copyMs), 'φ / copy': round(r.ratio) })));

console.log('3. Browser: input-to-paint (ms), 200 inputs per gesture, one per animation frame');
const browser = await browserBench();
console.table(browser.map((r) => ({
  scene: r.scene, gesture: r.gesture, samples: r.samples, p50: round(r.p50), p95: round(r.p95), 'long tasks': r.longTasks, 'p95 / baseline p95': round(r.ratio),
})));

console.log('4. Bundle: gzipped JavaScript');
const bundle = bundleBench();
const initialGzip = bundle.filter((r) => r.role === 'initial').reduce((sum, r) => sum + r.gzipBytes, 0);
console.table(bundle);
console.log(`initial JavaScript: ${(initialGzip / 1024).toFixed(1)} KiB gzip`);

writeFileSync(
  'bench/results.json',
  `${JSON.stringify({ date: new Date().toISOString(), commit, machine, kernel, phi, browser, bundle: { files: bundle, initialGzipBytes: initialGzip } }, null, 2)}\n`,
);
console.log('wrote bench/results.json');
