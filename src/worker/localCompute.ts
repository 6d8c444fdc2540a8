import { curveLayout, levelsValueCount, phiSampleCount } from '../core/index';
import { maskFor } from './maskFor';
import { createBufferPool } from './bufferPool';
import type { FrameParams } from './client';
import { computeFrame, errorResult } from './compute';
import type { FrameResult, WorkerResponse } from './protocol';
import { createSchemeCache, schemeKey } from './schemeCache';

/**
 * The main thread's budget for computing a frame itself, in the animation frame that draws it. A frame is
 * computed here when it makes at most SYNC_VALUES numbers (curve, level polygons and φ together) and the
 * recent compute rate (milliseconds per number, over the last frames computed anywhere that reused their
 * scheme's mask and φ) says it takes at most SYNC_MS. Anything larger goes to the worker. The default scene
 * makes about 10^4 numbers in under a millisecond.
 */
export const SYNC_VALUES = 2 ** 17;
export const SYNC_MS = 4;

/** How much of the rate each new measurement makes up: the last few frames count most. */
const RATE_WEIGHT = 0.25;

/** Frames computed on the main thread with the worker's own function, computeFrame, within a budget. */
export interface LocalCompute {
  /** Whether the frame fits the main thread's budget. */
  fits(params: FrameParams): boolean;
  /** Computes the frame now; never throws (a fault becomes an ErrorResult, as in the worker). */
  compute(params: FrameParams, id: number): WorkerResponse;
  /** Learns the compute rate from a frame computed here or by the worker. */
  learn(result: FrameResult): void;
  /** Hands back a frame that is no longer drawn, to compute later frames into; false if it was not computed here. */
  recycle(result: FrameResult): boolean;
}

/** The numbers a frame makes: curve and polygon points in x, y pairs, and φ in x, y; Infinity if it cannot be made. */
export function frameValues(params: FrameParams): number {
  try {
    const mask = maskFor(params.scheme);
    const n = params.points.length / 2;
    const layout = curveLayout(n, mask, params.level, params.closed, params.ends);
    return 2 * layout.count + levelsValueCount(n, mask, params.levels, params.closed) + 2 * phiSampleCount(mask, params.phiLevel);
  } catch {
    // The worker says what is wrong; the main thread does not try.
    return Number.POSITIVE_INFINITY;
  }
}

export function createLocalCompute(): LocalCompute {
  const pool = createBufferPool(8, 2 ** 24);
  const cache = createSchemeCache(4, pool);
  let msPerValue: number | null = null;
  let lastScheme: string | null = null;
  const mine = new WeakSet<FrameResult>();

  const learn = (values: number, ms: number): void => {
    if (!(values > 0 && ms >= 0 && Number.isFinite(values))) return;
    const rate = ms / values;
    msPerValue = msPerValue === null ? rate : msPerValue + RATE_WEIGHT * (rate - msPerValue);
  };

  return {
    fits(params) {
      const values = frameValues(params);
      return values <= SYNC_VALUES && (msPerValue === null || values * msPerValue <= SYNC_MS);
    },
    compute(params, id) {
      try {
        const response = computeFrame({ ...params, type: 'frame', id }, cache, pool);
        if (response.type === 'frame') mine.add(response);
        return response;
      } catch (error) {
        return errorResult(id, `The computation failed: ${error instanceof Error ? error.message : String(error)}`);
      }
    },
    learn(result) {
      const scheme = `${schemeKey(result.scheme)} phiLevel=${result.phiLevel}`;
      const repeated = scheme === lastScheme;
      lastScheme = scheme;
      // A frame of a new scheme also made its mask, φ and properties, once, often through kernels not yet
      // compiled (a change of N is a new mask length): its time says nothing of the next frame's.
      if (!repeated) return;
      learn(result.curve.length + result.levels.reduce((sum, level) => sum + level.length, 0) + 2 * result.phi.x.length, result.computeMs);
    },
    recycle(result) {
      if (!mine.has(result)) return false;
      mine.delete(result);
      for (const array of [result.curve, ...result.levels, result.phi.x, result.phi.y]) pool.give(array.buffer as ArrayBuffer);
      return true;
    },
  };
}
