import { makeMask } from '../schemes/index';
import { curveLayout, levelsValueCount, phiSampleCount } from '../core/index';
import { createBufferPool } from './bufferPool';
import type { FrameParams } from './client';
import { computeFrame, errorResult } from './compute';
import type { FrameResult, WorkerResponse } from './protocol';
import { createSchemeCache } from './schemeCache';

/**
 * The main thread's budget for computing a frame itself, in the animation frame that draws it. A frame of at
 * most SYNC_ALWAYS_VALUES numbers (curve, level polygons and φ together) is always computed here. A larger one
 * is computed here when it makes at most SYNC_VALUES numbers and the recent compute rate says it takes at most
 * SYNC_MS. The rate is milliseconds per number of the curve and polygons alone (a new scheme's mask, φ and
 * properties are a one-off), the median over the last RATE_SAMPLES frames computed anywhere. Anything else goes
 * to the worker. The default scene and the 400-point stress scene make about 10^4 numbers, in under a
 * millisecond once the kernels are compiled.
 */
export const SYNC_VALUES = 2 ** 17;
export const SYNC_MS = 4;
/**
 * Even at ten times the warm rate (a cold kernel, a busy machine) this many numbers cost a few milliseconds,
 * while the worker's reply to a key press waits at least a frame: Chromium holds it until the next frame is out.
 */
export const SYNC_ALWAYS_VALUES = 2 ** 15;

/** Frames the rate is the median of: one slow frame (a first run, a pre-emption) moves it not at all. */
const RATE_SAMPLES = 5;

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
    const mask = makeMask(params.scheme);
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
  const rates: number[] = [];
  const mine = new WeakSet<FrameResult>();

  const msPerValue = (): number | null => {
    if (rates.length === 0) return null;
    const sorted = [...rates].sort((a, b) => a - b);
    return sorted[Math.floor(sorted.length / 2)]!;
  };

  return {
    fits(params) {
      const values = frameValues(params);
      if (values <= SYNC_ALWAYS_VALUES) return true;
      const rate = msPerValue();
      return values <= SYNC_VALUES && (rate === null || values * rate <= SYNC_MS);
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
