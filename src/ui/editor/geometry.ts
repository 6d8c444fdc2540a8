import type { Point } from '../../state/types';

/** The edge of a polygon nearest to a point: edge i joins points i and i + 1 (wrapping when closed). */
export interface NearestEdge {
  readonly index: number;
  /** Parameter in [0, 1] of the nearest point on the edge, from its first endpoint. */
  readonly t: number;
  readonly distance: number;
}

/** Parameter t ∈ [0, 1] of the point of segment ab nearest to p (0 for a degenerate segment). */
export function projectionParameter(a: Point, b: Point, p: Point): number {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const lengthSquared = dx * dx + dy * dy;
  if (lengthSquared === 0) return 0;
  const t = ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / lengthSquared;
  return Math.min(1, Math.max(0, t));
}

function distanceAt(a: Point, b: Point, t: number, p: Point): number {
  return Math.hypot(a[0] + t * (b[0] - a[0]) - p[0], a[1] + t * (b[1] - a[1]) - p[1]);
}

/** Euclidean distance from p to the segment ab. */
export function distanceToSegment(a: Point, b: Point, p: Point): number {
  return distanceAt(a, b, projectionParameter(a, b, p), p);
}

/** The polygon edge nearest to p (the first of equals), or null when there are fewer than two points. */
export function nearestEdge(points: readonly Point[], closed: boolean, p: Point): NearestEdge | null {
  const n = points.length;
  if (n < 2) return null;
  const edges = closed ? n : n - 1;
  let best: NearestEdge | null = null;
  for (let i = 0; i < edges; i++) {
    const a = points[i] as Point;
    const b = points[(i + 1) % n] as Point;
    const t = projectionParameter(a, b, p);
    const distance = distanceAt(a, b, t, p);
    if (best === null || distance < best.distance) best = { index: i, t, distance };
  }
  return best;
}

/**
 * Where a point inserted at p belongs, as an index for insertPoint: after the first endpoint of
 * the nearest edge; for an open polygon, before the first point or after the last when p lies
 * beyond that end.
 */
export function insertionIndex(points: readonly Point[], closed: boolean, p: Point): number {
  const n = points.length;
  const edge = nearestEdge(points, closed, p);
  if (edge === null) return n;
  if (!closed && edge.index === 0 && edge.t === 0) return 0;
  if (!closed && edge.index === n - 2 && edge.t === 1) return n;
  return edge.index + 1;
}
