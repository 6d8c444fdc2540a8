import { checkFinite } from '../internal/limits';
import type { Points } from '../types';

/** Relative tolerance of the shape checks: far above rounding (about 1e-16), far below anything visible. */
export const SHAPE_TOLERANCE = 1e-9;

/** Throws unless `points` holds finite x, y pairs; returns their number. `name` names the parameter. */
export function checkPlanar(points: Points, name: string): number {
  if (points.length % 2 !== 0) throw new RangeError(`${name} must hold x, y pairs (an even length), got length ${points.length}.`);
  for (let i = 0; i < points.length; i++) checkFinite(points[i]!, `${name}[${i}]`);
  return points.length / 2;
}

/** The diagonal of the smallest axis-aligned box holding the points (0 for none): the size tolerances scale with. */
export function extent(points: Points): number {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (let i = 0; i + 1 < points.length; i += 2) {
    minX = Math.min(minX, points[i]!);
    maxX = Math.max(maxX, points[i]!);
    minY = Math.min(minY, points[i + 1]!);
    maxY = Math.max(maxY, points[i + 1]!);
  }
  return points.length < 2 ? 0 : Math.hypot(maxX - minX, maxY - minY);
}
