import { defineConfig } from 'vitest/config';

// A relative base makes dist/ work from any sub-path of any static host.
export default defineConfig({
  base: './',
  worker: { format: 'es' },
  build: { target: 'es2022', sourcemap: false },
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
    // Property tests on a 2-core machine can take seconds; a time-out there is not a failure of the math.
    testTimeout: 30_000,
  },
});
