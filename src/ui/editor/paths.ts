import type { Point } from '../../state/types';

const DIGITS = 6;

// One array of per-vertex pieces, reused by every call: a 3600-point curve drawn each frame then allocates
// only its strings, and joining them once is cheaper than growing one string piece by piece.
const pieces: string[] = [];

function finish(count: number, closed: boolean): string {
  if (closed && count > 1) pieces[count++] = 'Z';
  pieces.length = count;
  return pieces.join('');
}

/** SVG path data of the polyline through interleaved coordinates [x0, y0, x1, y1, …], closed with Z. */
export function polylinePath(xy: ArrayLike<number>, closed: boolean): string {
  const count = Math.floor(xy.length / 2);
  if (count === 0) return '';
  for (let i = 0; i < count; i++) {
    pieces[i] = (i === 0 ? 'M' : 'L') + (xy[2 * i] as number).toFixed(DIGITS) + ',' + (xy[2 * i + 1] as number).toFixed(DIGITS);
  }
  return finish(count, closed);
}

/** SVG path data of the polygon through the control points, closed with Z. */
export function polygonPath(points: readonly Point[], closed: boolean): string {
  const count = points.length;
  if (count === 0) return '';
  for (let i = 0; i < count; i++) {
    const p = points[i] as Point;
    pieces[i] = (i === 0 ? 'M' : 'L') + p[0].toFixed(DIGITS) + ',' + p[1].toFixed(DIGITS);
  }
  return finish(count, closed);
}

/** One path data string holding every polyline as its own subpath. */
export function polylinesPath(lines: readonly ArrayLike<number>[], closed: boolean): string {
  let d = '';
  for (const line of lines) d += polylinePath(line, closed);
  return d;
}

/**
 * SVG path data of the points as unjoined dots (zero-length segments, drawn round by the stroke's cap): a limit
 * that is not continuous, where a polyline would invent the values between its pieces. Repeats are drawn once.
 */
export function dotsPath(xy: ArrayLike<number>): string {
  const count = Math.floor(xy.length / 2);
  let d = '';
  let lastX = Number.NaN;
  let lastY = Number.NaN;
  for (let i = 0; i < count; i++) {
    const x = xy[2 * i] as number;
    const y = xy[2 * i + 1] as number;
    if (x === lastX && y === lastY) continue;
    lastX = x;
    lastY = y;
    d += 'M' + x.toFixed(DIGITS) + ',' + y.toFixed(DIGITS) + 'h0';
  }
  return d;
}
