import { importJson } from '../../state/json';
import type { DesignResult } from '../../state/result';
import type { ImportRequest, ImportResponse } from './importProtocol';

export type ImportProgress = Extract<ImportResponse, { type: 'progress' }>;

/** Reads and checks a file in the import worker; the page only hears progress and the result. */
export interface ImportClient {
  read(file: File, onProgress: (progress: ImportProgress) => void): Promise<DesignResult>;
}

/** This exact `new URL(…, import.meta.url)` form lets Vite bundle the worker (loaded on the first import only). */
function spawnImportWorker(): Worker {
  return new Worker(new URL('./importWorker.ts', import.meta.url), { type: 'module' });
}

/**
 * One worker for imports, started on first use. A newer file wins: an older one's result is dropped. Where no
 * worker can start, the file is read on the page, as before.
 */
export function createImportClient(spawn: () => Worker = spawnImportWorker): ImportClient {
  let worker: Worker | null = null;
  let nextId = 0;
  let waiting: { readonly id: number; readonly resolve: (result: DesignResult) => void; readonly onProgress: (p: ImportProgress) => void } | null = null;

  const start = (): Worker | null => {
    if (worker !== null) return worker;
    try {
      worker = spawn();
    } catch {
      return null;
    }
    worker.onmessage = (event: MessageEvent<ImportResponse>) => {
      const response = event.data;
      if (waiting === null || response.id !== waiting.id) return;
      if (response.type === 'progress') {
        waiting.onProgress(response);
        return;
      }
      const { resolve } = waiting;
      waiting = null;
      resolve(response.result);
    };
    worker.onerror = (event) => {
      event.preventDefault();
      const stale = waiting;
      waiting = null;
      worker?.terminate();
      worker = null;
      stale?.resolve({ ok: false, error: 'the import worker failed; try again' });
    };
    return worker;
  };

  return {
    read(file, onProgress) {
      const running = start();
      if (running === null) return file.text().then(importJson, () => ({ ok: false, error: 'it could not be read' }));
      waiting?.resolve({ ok: false, error: 'a newer file was chosen' });
      const id = ++nextId;
      return new Promise<DesignResult>((resolve) => {
        waiting = { id, resolve, onProgress };
        running.postMessage({ id, file } satisfies ImportRequest);
      });
    },
  };
}
