import { runConversion } from './convertJob';
import type { ConvertRequest, ConvertResponse } from './convertProtocol';
import { createStoppableWorker, type StoppableWorkerLike } from '../../worker/stoppableWorker';

export interface CurveConverter {
  /** The conversion of the newest request; an older request that is still running is stopped and resolves to null. */
  convert(request: Omit<ConvertRequest, 'id'>): Promise<ConvertResponse | null>;
}

/** This exact `new URL(…, import.meta.url)` form lets Vite bundle the worker. */
function spawnConvertWorker(): Worker {
  return new Worker(new URL('./convertWorker.ts', import.meta.url), { type: 'module' });
}

/** Conversions in a worker, started on first use, or on the page where none starts (see createStoppableWorker). */
export function createCurveConverter(spawn: () => StoppableWorkerLike<ConvertRequest> = spawnConvertWorker): CurveConverter {
  const worker = createStoppableWorker<ConvertRequest, ConvertResponse>(spawn, runConversion);
  return { convert: (request) => worker.run(request) };
}
