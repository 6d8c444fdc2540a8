import { runConversion } from './convertJob';
import type { ConvertRequest, ConvertResponse } from './convertProtocol';

export interface CurveConverter {
  /** The conversion of the newest request; an older request that is still running is stopped and never answers. */
  convert(request: Omit<ConvertRequest, 'id'>): Promise<ConvertResponse | null>;
}

/** This exact `new URL(…, import.meta.url)` form lets Vite bundle the worker. */
function spawnConvertWorker(): Worker {
  return new Worker(new URL('./convertWorker.ts', import.meta.url), { type: 'module' });
}

/**
 * Conversions in a worker, started on first use. A newer request stops the worker that runs an older one (a fit
 * cannot be interrupted otherwise) and the older one resolves to null. Where no worker can start, or it fails,
 * the conversion runs on the page.
 */
export function createCurveConverter(spawn: () => Worker = spawnConvertWorker): CurveConverter {
  let worker: Worker | null = null;
  let busy: { id: number; resolve: (response: ConvertResponse | null) => void } | null = null;
  let nextId = 0;
  let broken = false;
  const stop = (): void => {
    worker?.terminate();
    worker = null;
  };
  return {
    convert(request) {
      const id = ++nextId;
      if (busy !== null) {
        busy.resolve(null);
        busy = null;
        stop();
      }
      if (broken) return Promise.resolve(runConversion({ ...request, id }));
      return new Promise((resolve) => {
        try {
          worker ??= spawn();
        } catch {
          broken = true;
          resolve(runConversion({ ...request, id }));
          return;
        }
        busy = { id, resolve };
        worker.onmessage = (event: MessageEvent<ConvertResponse>) => {
          if (busy?.id !== event.data.id) return;
          busy = null;
          resolve(event.data);
        };
        worker.onerror = (event) => {
          event.preventDefault();
          broken = true;
          stop();
          if (busy?.id === id) busy = null;
          resolve(runConversion({ ...request, id }));
        };
        worker.postMessage({ ...request, id });
      });
    },
  };
}
