import { importJson } from '../../state/json';
import type { DesignResult } from '../../state/result';
import { fileText } from './fileText';
import { locale, t } from '../../i18n/catalog';
import type { LocaleTag } from '../../i18n/locales';
import type { ImportRequest, ImportResponse } from './importProtocol';

export type ImportProgress = Extract<ImportResponse, { type: 'progress' }>;

/** Reads and checks a file in the import worker; the page only hears progress and the result. */
export interface ImportClient {
  read(file: File, onProgress: (progress: ImportProgress) => void): Promise<DesignResult>;
}

/** How long the import worker may stay silent (no progress, no result) before it is taken to be stuck. */
export const IMPORT_SILENCE_MS = 10_000;

/** This exact `new URL(…, import.meta.url)` form lets Vite bundle the worker (loaded on the first import only). */
function spawnImportWorker(): Worker {
  return new Worker(new URL('./importWorker.ts', import.meta.url), { type: 'module' });
}

type Waiting = { readonly id: number; readonly resolve: (result: DesignResult) => void; readonly onProgress: (p: ImportProgress) => void };

/**
 * One worker for imports, started on first use. A newer file wins: an older one's result is dropped. A worker that
 * fails, or says nothing for IMPORT_SILENCE_MS, is stopped and the file's read fails with the reason; the next
 * file starts a new one. Where no worker can start, the file is read on the page, as before.
 */
export function createImportClient(spawn: () => Worker = spawnImportWorker, silenceMs = IMPORT_SILENCE_MS): ImportClient {
  let worker: Worker | null = null;
  let nextId = 0;
  let waiting: Waiting | null = null;
  let watchdog: ReturnType<typeof setTimeout> | null = null;

  const settle = (result: DesignResult): void => {
    if (watchdog !== null) clearTimeout(watchdog);
    watchdog = null;
    const stale = waiting;
    waiting = null;
    stale?.resolve(result);
  };

  const abandon = (error: string): void => {
    worker?.terminate();
    worker = null;
    settle({ ok: false, error });
  };

  const watch = (): void => {
    if (watchdog !== null) clearTimeout(watchdog);
    watchdog = setTimeout(() => abandon(t('import.silent', { s: silenceMs / 1000 })), silenceMs);
  };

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
        watch();
        waiting.onProgress(response);
        return;
      }
      settle(response.result);
    };
    worker.onerror = (event) => {
      event.preventDefault();
      abandon(t('import.failed'));
    };
    return worker;
  };

  return {
    read(file, onProgress) {
      const running = start();
      if (running === null) return fileText(file).then(importJson, () => ({ ok: false, error: t('import.unreadable') }));
      settle({ ok: false, error: t('import.superseded') });
      const id = ++nextId;
      return new Promise<DesignResult>((resolve) => {
        waiting = { id, resolve, onProgress };
        watch();
        running.postMessage({ id, file, locale: locale() as LocaleTag } satisfies ImportRequest);
      });
    },
  };
}
