import { defineConfig } from 'vitest/config';
import { serviceWorker } from './scripts/serviceWorkerPlugin';

// A relative base makes dist/ work from any sub-path of any static host; so do the service worker's relative URLs.
export default defineConfig({
  base: './',
  worker: { format: 'es' },
  build: { target: 'es2022', sourcemap: false },
  plugins: [serviceWorker()],
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
    // Property tests on a 2-core machine can take seconds; a time-out there is not a failure of the math.
    testTimeout: 30_000,
  },
});
