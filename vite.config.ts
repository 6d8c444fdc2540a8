import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vitest/config';
import { serviceWorker } from './scripts/serviceWorkerPlugin';

interface ModuleGraph {
  getModuleInfo(id: string): { readonly importedIds: readonly string[] } | null;
}

const MAIN = fileURLToPath(new URL('./src/main.ts', import.meta.url));

let firstDownload: Set<string> | null = null;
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
  return firstDownload.has(id) ? 'app' : undefined;
}

// A relative base makes dist/ work from any sub-path of any static host; so do the service worker's relative URLs.
export default defineConfig({
  base: './',
  worker: { format: 'es' },
  build: {
    target: 'es2022',
    sourcemap: false,
    rollupOptions: {
      output: { manualChunks: (id, graph) => firstChunk(id, graph) },
    },
  },
  plugins: [serviceWorker()],
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
    setupFiles: ['tests/unit/lateEnglish.ts'],
    // Property tests on a 2-core machine can take seconds; a time-out there is not a failure of the math.
    testTimeout: 30_000,
  },
});
