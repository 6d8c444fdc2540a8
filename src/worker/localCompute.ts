import { MAX_PAGE_POOLED_BYTES, MAX_POOLED_BUFFERS, RATE_SAMPLES } from '../core/budgets';
import { createBufferPool } from './bufferPool';
import type { FrameParams } from './client';
import { computeFrame, errorResult } from './compute';
import type { FrameResult, WorkerResponse } from './protocol';
import { createSchemeCache } from './schemeCache';
import { t } from '../i18n/catalog';
import { coreErrorText } from '../i18n/coreErrors';

/** Frames computed on the main thread with the worker's own function, computeFrame, within a budget. */
export interface LocalCompute {
  /**
   * The recent compute rate, ms per number of the curve and polygons alone (a new scheme's mask, φ and properties
   * are a one-off), the median over the last RATE_SAMPLES frames computed anywhere; null before any. planFrame decides with it.
   */
  rate(): number | null;
  /**
   * Computes the next part of a frame's scheme not computed yet (the mask's properties, then φ) into the cache,
   * so that its compute() does only the curve: each part in a task of its own before the page's first frame.
   * True while a part is left; a fault is left for compute() to report.
   */
  warm(params: FrameParams): boolean;
  /** Computes the frame now; never throws (a fault becomes an ErrorResult, as in the worker). */
  compute(params: FrameParams, id: number): WorkerResponse;
  /** Learns the compute rate from a frame computed here or by the worker. */
  learn(result: FrameResult): void;
  /** Hands back a frame that is no longer drawn, to compute later frames into; false if it was not computed here. */
  recycle(result: FrameResult): boolean;
}

export function createLocalCompute(): LocalCompute {
  const pool = createBufferPool(MAX_POOLED_BUFFERS, MAX_PAGE_POOLED_BYTES);
  const cache = createSchemeCache(4, pool);
  const rates: number[] = [];
  const mine = new WeakSet<FrameResult>();

  const msPerValue = (): number | null => {
    if (rates.length === 0) return null;
    const sorted = [...rates].sort((a, b) => a - b);
    return sorted[Math.floor(sorted.length / 2)]!;
  };

  return {
    rate: msPerValue,
    warm(params) {
      try {
        if (cache.analyse(params.scheme)) return true;
        cache.get(params.scheme, params.phiLevel);
      } catch {
        // compute() says what was wrong.
      }
      return false;
    },
    compute(params, id) {
      try {
        const response = computeFrame({ ...params, type: 'frame', id }, cache, pool);
        if (response.type === 'frame') mine.add(response);
        // On the page, unlike in the worker, the catalog is at hand: the core's refusal is said in the page's language.
        return response.type === 'error' ? errorResult(id, coreErrorText(response.error)) : response;
      } catch (error) {
        return errorResult(id, t('refuse.worker.failed', { detail: error instanceof Error ? error.message : String(error) }));
      }
    },
    learn(result) {
      const values = result.curve.length + result.levels.reduce((sum, level) => sum + level.length, 0);
      const ms = result.computeMs - result.schemeMs;
      if (!(values > 0 && ms >= 0)) return;
      rates.push(ms / values);
      if (rates.length > RATE_SAMPLES) rates.shift();
    },
    recycle(result) {
      if (!mine.has(result)) return false;
      mine.delete(result);
      for (const array of [result.curve, ...result.levels, result.phi.x, result.phi.y]) pool.give(array.buffer as ArrayBuffer);
      return true;
    },
  };
}
