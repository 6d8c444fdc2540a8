import type { FitJobKind, FitJobs, FitRequest, FitResponse } from './fitJobs';
import { createStoppableWorker, type StoppableWorkerLike } from '../stoppableWorker';

export interface FitClient {
  /** The answer to the newest request of its kind; an older one still running is stopped and resolves to null. */
  run<K extends FitJobKind>(kind: K, input: Parameters<FitJobs[K]>[0]): Promise<FitResponse<K> | null>;
}

/** This exact `new URL(…, import.meta.url)` form lets Vite bundle the worker. */
function spawnFitWorker(): Worker {
  return new Worker(new URL('./fitWorker.ts', import.meta.url), { type: 'module' });
}

/** On the page where no worker starts: the core's fit arrives in a chunk of its own, never in the first download. */
async function onPage(request: FitRequest): Promise<FitResponse> {
  const { runFitRequest } = await import('./fitJobs');
  return runFitRequest(request);
}

/** Fits and distances in a worker of their own, started on first use (see createStoppableWorker). */
export function createFitClient(spawn: () => StoppableWorkerLike<FitRequest> = spawnFitWorker): FitClient {
  const worker = createStoppableWorker<FitRequest, FitResponse>(spawn, onPage);
  return {
    run<K extends FitJobKind>(kind: K, input: Parameters<FitJobs[K]>[0]) {
      return worker.run({ kind, input } as Omit<FitRequest, 'id'>) as Promise<FitResponse<K> | null>;
    },
  };
}
