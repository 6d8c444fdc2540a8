import { bBasisBlocks, limitPoints, openCurveEPI, supportLength, type Mask, type MaskInfo } from '../core/index';
import { transposeApply } from '../core/bbasis';
import { checkLevel, curveValueCount, largestLevel, polygonValueCount } from './levelCap';
import type { ErrorResult, FrameRequest, WorkerResponse } from './protocol';
import { createBufferPool, type BufferPool } from './bufferPool';
import { createSchemeCache, type SchemeCache } from './schemeCache';
import { subdividedCurve, type SubdividedCurve } from './subdividedCurve';

/**
 * One frame: the mask, its properties, φ, the limit curve (19) and the level polygons (20) for a request.
 * Levels over the 2^22-value cap are lowered (capped = true); any other bad input gives an ErrorResult.
 * The curve and polygons are computed into buffers from `pool` where it has them.
 */
export function computeFrame(
  request: FrameRequest,
  cache: SchemeCache = createSchemeCache(1),
  pool: BufferPool = createBufferPool(0),
): WorkerResponse {
  const start = performance.now();
  try {
    const scheme = cache.get(request.scheme, request.phiLevel);
    const { mask, info, phi } = scheme;
    // The core's own check of the points, before any subdivision, so that a refusal names the caller's
    // points (and the level search below meets only valid counts); level 0 costs O(n).
    limitPoints(request.points, mask, 0, { closed: request.closed });
    const n = request.points.length / 2;
    const level = largestLevel(request.level, 'level', (j) => curveValueCount(n, mask, j, request.closed));
    checkLevel(request.levels, 'levels');
    const wanted = Math.min(request.levels, level);
    const count = largestLevel(wanted, 'levels', (k) => polygonValueCount(n, mask, k, request.closed));
    const { curve, levels, endsFallback } = curveWithFallback(request, mask, level, count, pool);
    return {
      type: 'frame',
      id: request.id,
      // Copies: the reply's buffers are transferred, and the cache must keep its own.
      mask: mask.coefficients.slice(),
      dilation: mask.dilation,
      curve,
      phi: { x: phi.x.slice(), y: phi.y.slice() },
      levels,
      info: copyInfo(info),
      level,
      capped: level < request.level || count < wanted || scheme.phiLevel < request.phiLevel,
      computeMs: performance.now() - start,
      ...(endsFallback === undefined ? {} : { endsFallback, warning: `Interpolated ends are not available here (${endsFallback}); drawing free ends.` }),
    };
  } catch (error) {
    if (error instanceof RangeError) return errorResult(request.id, error.message);
    throw error;
  }
}

/** The ErrorResult for a request that the core refused. */
export function errorResult(id: number, message: string): ErrorResult {
  return { type: 'error', id, message };
}

/**
 * End-point interpolation needs a blending B-basis, which some masks do not give (a_0 = 0, as at h = 0, or
 * no total positivity): then the free-ends curve is drawn and the reason is passed on, so the canvas is never blank.
 */
function curveWithFallback(
  request: FrameRequest, mask: Mask, level: number, count: number, pool: BufferPool,
): SubdividedCurve & { readonly endsFallback?: string } {
  try {
    return curveOf(request, mask, level, count, pool);
  } catch (error) {
    if (!(error instanceof RangeError) || request.closed || request.ends !== 'interpolate') throw error;
    const free = subdividedCurve(request.points, mask, level, count, false, pool);
    return { ...free, endsFallback: error.message.trim().replace(/\.+$/, '') };
  }
}

function curveOf(request: FrameRequest, mask: Mask, level: number, count: number, pool: BufferPool): SubdividedCurve {
  if (!request.closed && request.ends === 'interpolate') {
    if (count === 0) return { curve: openCurveEPI(request.points, mask, level), levels: [] };
    // The polygons that converge to Σ P_i b_i are those of Q = Cᵀ P (§3), so it is Q that is subdivided.
    const beta = request.points.length / 2 - supportLength(mask) + 1;
    const transformed = transposeApply(bBasisBlocks(mask, 0, beta), request.points, 2);
    return subdividedCurve(transformed, mask, level, count, false, pool);
  }
  return subdividedCurve(request.points, mask, level, count, request.closed, pool);
}

function copyInfo(info: MaskInfo): MaskInfo {
  return { ...info, remainder: info.remainder.slice(), roots: info.roots.map((root) => ({ ...root })) };
}
