/** Starts the compute worker; this exact `new URL(…, import.meta.url)` form lets Vite bundle it. */
export function spawnWorker(): Worker {
  return new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' });
}
