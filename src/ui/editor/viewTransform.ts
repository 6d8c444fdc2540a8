import type { Point } from '../../state/types';

/**
 * The editor's map from data to screen: x right and y up in data, y down on screen.
 * screen = (x + k·u, y − k·v); the same {k, x, y} d3-zoom keeps, with the data y axis flipped.
 */
export interface ViewTransform {
  readonly k: number;
  readonly x: number;
  readonly y: number;
}

export interface Bounds {
  readonly minX: number;
  readonly minY: number;
  readonly maxX: number;
  readonly maxY: number;
}

/** Zoom scales (pixels per data unit) the editor allows. */
export const SCALE_EXTENT: readonly [number, number] = [1e-6, 1e9];

/** Screen position of a data point. */
export function toScreen(t: ViewTransform, p: Point): Point {
  return [t.x + t.k * p[0], t.y - t.k * p[1]];
}

/** Data position of a screen point. */
export function toData(t: ViewTransform, s: Point): Point {
  return [(s[0] - t.x) / t.k, (t.y - s[1]) / t.k];
}

/** The SVG transform attribute that draws data coordinates on screen. */
export function matrixAttribute(t: ViewTransform): string {
  return `matrix(${t.k},0,0,${-t.k},${t.x},${t.y})`;
}

/** Smallest axis-aligned box holding every point, or null for no points. */
export function pointBounds(points: readonly Point[]): Bounds | null {
  if (points.length === 0) return null;
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (const [x, y] of points) {
    minX = Math.min(minX, x);
    minY = Math.min(minY, y);
    maxX = Math.max(maxX, x);
    maxY = Math.max(maxY, y);
  }
  return { minX, minY, maxX, maxY };
}

/**
 * `bounds` grown to hold the interleaved (x, y) pairs of `xy` that lie within one span of it: a curve whose φ takes
 * negative values overshoots its polygon's box (h < 0), while a curve farther out is a stale frame of another design.
 */
export function withNearCoordinates(bounds: Bounds, xy: Float64Array): Bounds {
  const reachX = Math.max(1, bounds.maxX - bounds.minX);
  const reachY = Math.max(1, bounds.maxY - bounds.minY);
  let { minX, minY, maxX, maxY } = bounds;
  for (let i = 0; i + 1 < xy.length; i += 2) {
    const x = xy[i]!;
    const y = xy[i + 1]!;
    if (!(Math.abs(x - (bounds.minX + bounds.maxX) / 2) <= reachX && Math.abs(y - (bounds.minY + bounds.maxY) / 2) <= reachY)) continue;
    minX = Math.min(minX, x);
    minY = Math.min(minY, y);
    maxX = Math.max(maxX, x);
    maxY = Math.max(maxY, y);
  }
  return { minX, minY, maxX, maxY };
}

/**
 * The transform that centres `bounds` in a width × height view, as large as fits inside a
 * `margin`-pixel border. A box with no extent on either axis is treated as one data unit wide.
 */
export function fitTransform(bounds: Bounds, width: number, height: number, margin: number): ViewTransform {
  const spanX = bounds.maxX - bounds.minX;
  const spanY = bounds.maxY - bounds.minY;
  const availableX = Math.max(1, width - 2 * margin);
  const availableY = Math.max(1, height - 2 * margin);
  const fits = Math.min(spanX > 0 ? availableX / spanX : Infinity, spanY > 0 ? availableY / spanY : Infinity);
  const raw = Number.isFinite(fits) ? fits : Math.min(availableX, availableY);
  const k = Math.min(SCALE_EXTENT[1], Math.max(SCALE_EXTENT[0], raw));
  const cx = (bounds.minX + bounds.maxX) / 2;
  const cy = (bounds.minY + bounds.maxY) / 2;
  return { k, x: width / 2 - k * cx, y: height / 2 + k * cy };
}
