/** Starts the compute worker; this exact `new URL(…, import.meta.url)` form lets Vite bundle it. */
export function spawnWorker(): Worker {
  return new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' });
}

/** Starts the teaching worker (figures, cascades, S f, B-bases). */
export function spawnJobWorker(): Worker {
  return new Worker(new URL('./jobWorker.ts', import.meta.url), { type: 'module' });
}
