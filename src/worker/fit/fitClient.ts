import type { FitJobKind, FitJobs, FitRequest, FitResponse } from './fitJobs';

export interface FitClient {
  /** The answer to the newest request of its kind; an older one still running is stopped and resolves to null. */
  run<K extends FitJobKind>(kind: K, input: Parameters<FitJobs[K]>[0]): Promise<FitResponse<K> | null>;
}

/** This exact `new URL(…, import.meta.url)` form lets Vite bundle the worker. */
function spawnFitWorker(): Worker {
  return new Worker(new URL('./fitWorker.ts', import.meta.url), { type: 'module' });
}

/** On the page where no worker starts: the core's fit arrives in a chunk of its own, never in the first download. */
async function onPage<K extends FitJobKind>(request: FitRequest<K>): Promise<FitResponse<K>> {
  const { runFitRequest } = await import('./fitJobs');
  return runFitRequest(request);
}

/**
 * Fits and distances in a worker of their own, started on first use. A newer request stops the worker that runs
 * an older one (a fit cannot be interrupted otherwise). Where no worker can start, or it fails, they run on the page.
 */
export function createFitClient(spawn: () => Worker = spawnFitWorker): FitClient {
  let worker: Worker | null = null;
  let busy: { id: number; resolve: (response: FitResponse | null) => void } | null = null;
  let nextId = 0;
  let broken = false;
  return {
    run<K extends FitJobKind>(kind: K, input: Parameters<FitJobs[K]>[0]): Promise<FitResponse<K> | null> {
      const request = { id: ++nextId, kind, input } as FitRequest<K>;
      if (busy !== null) {
        busy.resolve(null);
        busy = null;
        worker?.terminate();
        worker = null;
      }
      if (broken) return onPage(request);
      return new Promise((resolve) => {
        try {
          worker ??= spawn();
        } catch {
          broken = true;
          resolve(onPage(request));
          return;
        }
        busy = { id: request.id, resolve: resolve as (response: FitResponse | null) => void };
        worker.onmessage = (event: MessageEvent<FitResponse<K>>) => {
          if (busy?.id !== event.data.id) return;
          busy = null;
          resolve(event.data);
        };
        worker.onerror = (event) => {
          event.preventDefault();
          broken = true;
          worker?.terminate();
          worker = null;
          if (busy?.id === request.id) busy = null;
          resolve(onPage(request));
        };
        worker.postMessage(request);
      });
    },
  };
}
