import { MAX_POLYLINE_LEVELS } from '../../core/budgets';
import { curvePoints } from '../../core/index';
import { flatPoints, type CurveSource } from './conversion';

/** Exact points at most this share of the tolerance apart: the polyline between them is the curve to within it. */
const SPACING = 0.25;

function distanceToChord(x: number, y: number, ax: number, ay: number, bx: number, by: number): number {
  const ex = bx - ax, ey = by - ay;
  const length2 = ex * ex + ey * ey;
  const s = length2 > 0 ? Math.min(1, Math.max(0, ((x - ax) * ex + (y - ay) * ey) / length2)) : 0;
  return Math.hypot(ax + s * ex - x, ay + s * ey - y);
}

/** The first level whose exact points lie at most `spacing` apart. */
function denseCurve(source: CurveSource, spacing: number): Float64Array {
  const points = flatPoints(source.points);
  for (let level = 1; level < MAX_POLYLINE_LEVELS; level++) {
    const xy = curvePoints(points, source.mask, level, { closed: source.closed, ends: source.ends });
    let widest = 0;
    for (let i = 2; i < xy.length; i += 2) widest = Math.max(widest, Math.hypot(xy[i]! - xy[i - 2]!, xy[i + 1]! - xy[i - 1]!));
    if (widest <= spacing) return xy;
  }
  throw new RangeError('the tolerance is too small for a polyline of this curve');
}

/**
 * A polyline through exact points of the curve, within `tolerance` of it: from each vertex, the farthest next
 * exact point whose chord passes within the tolerance (less the dense points' own sagitta) of every point between.
 * Interleaved [x0, y0, …]; a closed curve's last vertex is not its first again.
 */
export function polylineWithin(source: CurveSource, tolerance: number): Float64Array {
  const xy = denseCurve(source, SPACING * tolerance);
  const count = xy.length / 2;
  const limit = (1 - SPACING) * tolerance;
  const end = source.closed ? count : count - 1;
  const at = (i: number): number => 2 * (i % count);
  const out: number[] = [xy[0]!, xy[1]!];
  const fits = (from: number, to: number): boolean => {
    const a = at(from), b = at(to);
    for (let k = from + 1; k < to; k++) if (distanceToChord(xy[at(k)]!, xy[at(k) + 1]!, xy[a]!, xy[a + 1]!, xy[b]!, xy[b + 1]!) > limit) return false;
    return true;
  };
  let start = 0;
  while (start < end) {
    // Doubling, then bisection: each try costs its run's length, so a long straight side stays cheap.
    let ok = start + 1;
    let bad = end + 1;
    for (let step = 2; start + step <= end; step *= 2) {
      if (!fits(start, start + step)) {
        bad = start + step;
        break;
      }
      ok = start + step;
    }
    if (bad === end + 1 && ok < end && fits(start, end)) ok = end;
    else {
      while (bad - ok > 1) {
        const middle = Math.floor((ok + bad) / 2);
        if (middle <= end && fits(start, middle)) ok = middle;
        else bad = middle;
      }
    }
    if (ok < end || !source.closed) out.push(xy[at(ok)]!, xy[at(ok) + 1]!);
    start = ok;
  }
  return Float64Array.from(out);
}
