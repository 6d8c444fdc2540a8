import { checkFinite } from '../internal/limits';
import type { Points } from '../types';
import { checkPlanar, extent, SHAPE_TOLERANCE } from './planar';
import { strictSignChanges } from './signChanges';

/** The straight line through two distinct points (the whole line, not the segment between them). */
export interface Line {
  readonly from: readonly [number, number];
  readonly to: readonly [number, number];
}

/** How often a control polygon and its limit curve cross one line, with the zero band both counts used. */
export interface CrossingCounts {
  readonly polygon: number;
  readonly curve: number;
  readonly tolerance: number;
}

function checkLine(line: Line): void {
  const [ax, ay] = line.from;
  const [bx, by] = line.to;
  checkFinite(ax, 'line.from x');
  checkFinite(ay, 'line.from y');
  checkFinite(bx, 'line.to x');
  checkFinite(by, 'line.to y');
  if (!(Math.hypot(bx - ax, by - ay) > 0)) throw new RangeError('line must have two distinct points, got from = to.');
}

/** Signed distance of every point from the line, positive on its left (looking from `from` to `to`). */
export function signedDistances(points: Points, line: Line): Float64Array {
  checkLine(line);
  const n = checkPlanar(points, 'points');
  const [ax, ay] = line.from;
  const length = Math.hypot(line.to[0] - ax, line.to[1] - ay);
  const ux = (line.to[0] - ax) / length;
  const uy = (line.to[1] - ay) / length;
  const out = new Float64Array(n);
  for (let i = 0; i < n; i++) out[i] = ux * (points[2 * i + 1]! - ay) - uy * (points[2 * i]! - ax);
  return out;
}

/** How many times a polyline (or, when closed, a polygon) crosses the line: S⁻ of the signed distances. */
export function lineCrossings(points: Points, closed: boolean, line: Line, tolerance: number): number {
  return strictSignChanges(signedDistances(points, line), closed, tolerance);
}

/**
 * Crossings of the line with the control polygon and with the sampled limit curve (Pitolli §1).
 * Distances within a band relative to the size count as zeros, so a tangent or a crossing at a vertex
 * is not split by rounding. The curve's band is twice the polygon's: a curve point is a convex
 * combination of vertices, so when every vertex on one side is within the polygon's band, the curve is
 * within it too up to rounding; a wider band only turns entries into zeros, which never adds changes.
 */
export function crossingCounts(polygon: Points, curve: Points, closed: boolean, line: Line): CrossingCounts {
  checkLine(line);
  const reach = Math.max(extent(polygon), extent(curve), farthest(polygon, line.from), Math.hypot(line.to[0] - line.from[0], line.to[1] - line.from[1]));
  const tolerance = SHAPE_TOLERANCE * reach;
  return {
    polygon: lineCrossings(polygon, closed, line, tolerance),
    curve: lineCrossings(curve, closed, line, 2 * tolerance),
    tolerance,
  };
}

function farthest(points: Points, [x, y]: readonly [number, number]): number {
  let best = 0;
  for (let i = 0; i + 1 < points.length; i += 2) best = Math.max(best, Math.hypot(points[i]! - x, points[i + 1]! - y));
  return best;
}
