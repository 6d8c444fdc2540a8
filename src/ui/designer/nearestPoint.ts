import type { Point } from '../../state/types';

/** A point of a polyline: its index and its distance from where the pointer is. */
export interface Nearest {
  readonly index: number;
  readonly distance: number;
}

/**
 * The point of the interleaved list [x0, y0, x1, y1, …] nearest to p (the first of equals), or null when
 * there is none or the nearest lies farther than maxDistance.
 */
export function nearestPoint(xy: ArrayLike<number>, p: Point, maxDistance = Infinity): Nearest | null {
  const count = Math.floor(xy.length / 2);
  let best = -1;
  let bestSquared = maxDistance * maxDistance;
  for (let i = 0; i < count; i++) {
    const dx = (xy[2 * i] as number) - p[0];
    const dy = (xy[2 * i + 1] as number) - p[1];
    const squared = dx * dx + dy * dy;
    if (squared < bestSquared || (best < 0 && squared <= bestSquared)) {
      best = i;
      bestSquared = squared;
    }
  }
  return best < 0 ? null : { index: best, distance: Math.sqrt(bestSquared) };
}
