import type { Points } from '../types';
import { checkPlanar, extent, SHAPE_TOLERANCE } from './planar';

/** Which way a polyline or polygon turns, ignoring collinear vertices. */
export interface Turning {
  /** Every turn that is not straight has the same sign, and the path never doubles back. */
  readonly oneWay: boolean;
  /** 1: left (counter-clockwise), −1: right, 0: straight throughout or mixed. */
  readonly direction: 1 | -1 | 0;
  /** The sum of the signed turning angles, in radians (±2π once around a convex polygon). */
  readonly totalTurn: number;
  /** Closed: a convex polygon (turns one way and winds once). Open: the same as oneWay. */
  readonly convex: boolean;
}

/**
 * The turning of a polygon (closed) or polyline (open), for the convexity badge. A vertex whose
 * distance from its longer edge's line is within 1e-9 of the size counts as collinear, so rounding,
 * tiny jitter and repeated points do not flip the answer; a collinear vertex that doubles back does.
 */
export function turning(points: Points, closed: boolean): Turning {
  checkPlanar(points, 'points');
  const tolerance = SHAPE_TOLERANCE * extent(points);
  const p = distinctPoints(points, closed, tolerance);
  const n = p.length / 2;
  let left = false, right = false, reversed = false, totalTurn = 0;
  const first = closed ? 0 : 1;
  const last = closed ? n : n - 1;
  for (let i = first; i < last && n >= 2; i++) {
    const a = ((i - 1 + n) % n) * 2, b = i * 2, c = ((i + 1) % n) * 2;
    const ex = p[b]! - p[a]!, ey = p[b + 1]! - p[a + 1]!;
    const fx = p[c]! - p[b]!, fy = p[c + 1]! - p[b + 1]!;
    const cross = ex * fy - ey * fx;
    const dot = ex * fx + ey * fy;
    totalTurn += Math.atan2(cross, dot);
    const height = cross / Math.max(Math.hypot(ex, ey), Math.hypot(fx, fy));
    if (Math.abs(height) > tolerance) {
      if (cross > 0) left = true;
      else right = true;
    } else if (dot < 0) reversed = true;
  }
  const oneWay = !reversed && !(left && right);
  const direction = !oneWay ? 0 : left ? 1 : right ? -1 : 0;
  const windsOnce = direction !== 0 && Math.abs(totalTurn - direction * 2 * Math.PI) < Math.PI;
  return { oneWay, direction, totalTurn, convex: closed ? oneWay && windsOnce : oneWay };
}

/** The points without consecutive repeats (within tolerance); a closed polygon also drops a repeat of its first point. */
function distinctPoints(points: Points, closed: boolean, tolerance: number): Float64Array {
  const kept: number[] = [];
  const same = (i: number, j: number) => Math.hypot(points[i]! - kept[j]!, points[i + 1]! - kept[j + 1]!) <= tolerance;
  for (let i = 0; i + 1 < points.length; i += 2) {
    if (kept.length > 0 && same(i, kept.length - 2)) continue;
    kept.push(points[i]!, points[i + 1]!);
  }
  if (closed && kept.length > 2 && Math.hypot(kept[0]! - kept[kept.length - 2]!, kept[1]! - kept[kept.length - 1]!) <= tolerance) {
    kept.length -= 2;
  }
  return Float64Array.from(kept);
}

/**
 * The vertices where a curve sampled as a polyline turns against `direction` (1 left, −1 right): its cross
 * product has the other sign and the vertex lies off the line of its neighbours by more than the shape tolerance.
 * These are where a convex polygon's curve fails to be convex. Open polylines skip their two ends.
 */
export function turnsAgainst(points: Points, closed: boolean, direction: 1 | -1): number[] {
  const n = checkPlanar(points, 'points');
  const tolerance = SHAPE_TOLERANCE * extent(points);
  const sites: number[] = [];
  for (let i = closed ? 0 : 1; i < (closed ? n : n - 1); i++) {
    const a = ((i - 1 + n) % n) * 2, b = i * 2, c = ((i + 1) % n) * 2;
    const ex = points[b]! - points[a]!, ey = points[b + 1]! - points[a + 1]!;
    const fx = points[c]! - points[b]!, fy = points[c + 1]! - points[b + 1]!;
    const cross = ex * fy - ey * fx;
    const longer = Math.max(Math.hypot(ex, ey), Math.hypot(fx, fy));
    if (longer > 0 && Math.sign(cross) === -direction && Math.abs(cross) / longer > tolerance) sites.push(i);
  }
  return sites;
}
