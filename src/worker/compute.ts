import { clausesText, limitExists, message, type MaskInfo, type MessageRef } from '../core/index';
import { createBufferPool, type BufferPool } from './bufferPool';
import { computeCurveFrame } from './curveFrame';
import type { ErrorResult, FrameRequest, WorkerResponse } from './protocol';
import { createSchemeCache, type SchemeCache } from './schemeCache';

/**
 * One frame: the mask, its properties, φ, the limit curve (19) and the level polygons (20) for a request.
 * At exactly the levels asked (planFrame chose them); a request over the hard budget or any other bad input gives an ErrorResult.
 * Pure apart from the cache and the pool it is given, so that the main thread can run it too.
 */
export function computeFrame(
  request: FrameRequest,
  cache: SchemeCache = createSchemeCache(1),
  pool: BufferPool = createBufferPool(0),
): WorkerResponse {
  const start = performance.now();
  try {
    const scheme = cache.get(request.scheme, request.phiLevel);
    const schemeMs = performance.now() - start;
    const frame = computeCurveFrame(request, scheme, pool);
    const noLimit = limitExists(scheme.info) ? undefined : noLimitWarning(scheme.info);
    const warning = noLimit === undefined ? frame.warning : englishWarning(scheme.info);
    // The info is copied: the reply's buffers are transferred, and the cache must keep its own.
    return { ...frame, ...(warning === undefined ? {} : { warning }), ...(noLimit === undefined ? {} : { warningMessage: noLimit }), type: 'frame', id: request.id, info: copyInfo(scheme.info), computeMs: performance.now() - start, schemeMs };
  } catch (error) {
    if (error instanceof RangeError) return errorResult(request.id, error.message);
    throw error;
  }
}

/** Why nothing is drawn as the limit of a mask without one (see limitExists). */
function noLimitWarning(info: MaskInfo): MessageRef {
  return message('reason.noLimit', { test: info.testMessage ?? info.test });
}

function englishWarning(info: MaskInfo): string {
  return `No limit curve is drawn for this mask: ${info.testMessage === undefined ? info.test : clausesText(info.testMessage)} The φ chart shows its cascade, which does not converge.`;
}

/** The ErrorResult for a request that the core refused. */
export function errorResult(id: number, error: string): ErrorResult {
  return { type: 'error', id, error };
}

function copyInfo(info: MaskInfo): MaskInfo {
  return { ...info, remainder: info.remainder.slice(), roots: info.roots.map((root) => ({ ...root })) };
}
