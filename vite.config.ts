import { availableParallelism } from 'node:os';
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vitest/config';
import { serviceWorker } from './scripts/serviceWorkerPlugin';
import { siteUrl } from './scripts/siteUrlPlugin';

interface ModuleGraph {
  getModuleInfo(id: string): { readonly importedIds: readonly string[] } | null;
}

const MAIN = fileURLToPath(new URL('./src/main.ts', import.meta.url));
/** <ripplet-editor>, built beside the app as element.js at the site's root (docs/embed.md). */
const ELEMENT = fileURLToPath(new URL('./src/element.ts', import.meta.url));

let firstDownload: Set<string> | null = null;
/**
 * The curve tools' math (the fit of a control polygon, the Bézier conversion): reached from main.ts only through
 * core/index's re-exports, which the page never calls before a tool is used, so Rollup may leave it to their chunks.
 */
const LATER = ['./src/core/fit/', './src/core/bezier/'].map((dir) => fileURLToPath(new URL(dir, import.meta.url)));
/**
 * Everything src/main.ts imports statically, in one chunk beside it. main.ts waits a task (a top-level await)
 * before building the page, and Rollup then keeps every module a lazy chunk shares out of the entry, each in a
 * chunk of its own: a dozen small files that gzip worse than one.
 */
function firstChunk(id: string, graph: ModuleGraph): string | undefined {
  if (firstDownload === null) {
    firstDownload = new Set();
    const stack = [...(graph.getModuleInfo(MAIN)?.importedIds ?? [])];
    while (stack.length > 0) {
      const next = stack.pop()!;
      if (firstDownload.has(next)) continue;
      firstDownload.add(next);
      stack.push(...(graph.getModuleInfo(next)?.importedIds ?? []));
    }
  }
  return firstDownload.has(id) && !LATER.some((dir) => id.startsWith(dir)) ? 'app' : undefined;
}

// A relative base makes dist/ work from any sub-path of any static host; so do the service worker's relative URLs.
export default defineConfig({
  base: './',
  worker: { format: 'es' },
  build: {
    target: 'es2022',
    sourcemap: false,
    rollupOptions: {
      input: { index: fileURLToPath(new URL('./index.html', import.meta.url)), element: ELEMENT },
      output: {
        manualChunks: (id, graph) => firstChunk(id, graph),
        entryFileNames: (chunk) => (chunk.name === 'element' ? 'element.js' : 'assets/[name]-[hash].js'),
      },
    },
  },
  plugins: [siteUrl(), serviceWorker()],
  test: {
    // Property tests on a 2-core machine can take seconds; a time-out there is not a failure of the math.
    testTimeout: 30_000,
    // Threads start faster than forked processes: the unit suite took 230 s against 390 s on the same 2 cores.
    pool: 'threads',
    // Vitest's default is one thread fewer than the cores: a single thread on a 2-core machine, whose main thread
    // then idles. One per core ran the unit suite in about half the time.
    maxWorkers: availableParallelism(),
    // Each test file re-imported its modules in a fresh context: three quarters of the suite's time went to
    // transforming and importing them again. Tests restore what they change (unmount, vi.restoreAllMocks).
    isolate: false,
    // The lazy chunks bring their English with them (src/i18n/late.ts); a unit test imports their modules directly.
    setupFiles: ['tests/unit/lateEnglish.ts'],
    // The views are tested in a DOM (tests/unit/ui/mount.ts mounts one on a real store); the rest runs in Node.
    projects: [
      { extends: true, test: { name: 'node', include: ['tests/unit/**/*.test.ts'], exclude: ['tests/unit/ui/**'], environment: 'node' } },
      { extends: true, test: { name: 'dom', include: ['tests/unit/ui/**/*.test.ts'], environment: 'happy-dom' } },
    ],
  },
});
