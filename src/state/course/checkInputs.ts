import { crossingCounts, turning, type MaskInfo } from '../../core/index';
import { schemesEqual } from '../design';
import type { AppState } from '../types';
import type { FrameResult } from '../../worker/protocol';

/** The newest frame when it was computed for the scheme on screen; null while that one is still being computed. */
export function liveFrame(state: AppState): FrameResult | null {
  const result = state.frame.result;
  return result !== null && schemesEqual(result.scheme, state.design.scheme) ? result : null;
}

export const liveInfo = (state: AppState): MaskInfo | null => liveFrame(state)?.info ?? null;

const polygonOf = (state: AppState): Float64Array => Float64Array.from(state.design.points.flat());

/** Closed: the shape is a convex polygon; open: it turns one way (the papers' convexity of an open curve). */
function shapeConvex(points: Float64Array, closed: boolean): boolean {
  if (points.length < 6) return false;
  const turn = turning(points, closed);
  return closed ? turn.convex : turn.oneWay && turn.direction !== 0;
}

export const polygonConvex = (state: AppState): boolean => shapeConvex(polygonOf(state), state.design.closed);

/** Whether the limit curve is convex (closed) or turns one way (open); null before its frame is there. */
export function curveConvex(state: AppState): boolean | null {
  const frame = liveFrame(state);
  if (frame === null || frame.curve.length < 6) return null;
  return shapeConvex(frame.curve, state.design.closed);
}

/** How often the Line tool's line crosses the polygon and the curve; null without a line or a frame. */
export function lineCounts(state: AppState): { readonly polygon: number; readonly curve: number } | null {
  const { line } = state.teach.shape;
  const frame = liveFrame(state);
  if (line === null || frame === null || frame.curve.length < 4) return null;
  try {
    return crossingCounts(polygonOf(state), frame.curve, state.design.closed, line);
  } catch {
    return null;
  }
}

/** The smallest value of φ's samples, relative to its largest (so that rounding is not a negative value). */
export function phiMinimum(state: AppState): number | null {
  const frame = liveFrame(state);
  if (frame === null || frame.phi.y.length === 0) return null;
  let min = Infinity;
  let max = 0;
  for (const y of frame.phi.y) {
    min = Math.min(min, y);
    max = Math.max(max, Math.abs(y));
  }
  return max === 0 ? min : min / max;
}

/** A parameter of the scheme on screen by its link name (h, N, M, m, l), or null when the scheme has none. */
export function schemeParam(state: AppState, name: string): number | null {
  const value = (state.design.scheme as unknown as Record<string, unknown>)[name];
  return typeof value === 'number' ? value : null;
}
