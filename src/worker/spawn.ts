import type { WorkerLike } from './client';
import { inThreadComputeWorker, inThreadJobWorker, spawnOr } from './inThread';
import type { JobWorkerLike } from './jobClient';

/** Told once per kind of worker that could not be started, with the browser's reason. */
export type OnFallback = (reason: string) => void;

/** Starts the compute worker; this exact `new URL(…, import.meta.url)` form lets Vite bundle it. */
export function spawnWorker(onFallback: OnFallback = () => {}): WorkerLike {
  return spawnOr<WorkerLike>(() => new Worker(new URL('./worker.ts', import.meta.url), { type: 'module' }), inThreadComputeWorker, onFallback);
}

/** Starts the teaching worker (figures, cascades, S f, B-bases). */
export function spawnJobWorker(onFallback: OnFallback = () => {}): JobWorkerLike {
  return spawnOr<JobWorkerLike>(() => new Worker(new URL('./jobWorker.ts', import.meta.url), { type: 'module' }), inThreadJobWorker, onFallback);
}
