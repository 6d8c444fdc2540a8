import { cubicPoint, distance, newtonStep, segmentDistance } from './cubic';
import { arc, type SampledCurve } from './sampledCurve';

const jet = new Float64Array(6);
const point = new Float64Array(2);
/** Parameters tried when a Newton search from the last one lands far: a rare fold of the nearest point. */
const SEARCH = 24;
/** The arc's points, kept between calls: the check reads every piece's. */
let scratch: Float64Array<ArrayBufferLike> = new Float64Array(0);

/**
 * The two-sided distance between the cubic at `at` in `segments` and the exact arc of samples c0 … c1: the
 * farthest sample from the cubic (nearest points by Newton's method from the previous sample's, and by a search
 * when that lands farther than `near`) and the farthest of twice as many points of the cubic from the arc's
 * polyline. Samples closer together than the error asked for make this the distance to the curve itself, to
 * within the polyline's sagitta. A piece found farther than `near` anywhere fails: that distance is returned at once.
 */
export function pieceError(segments: ArrayLike<number>, at: number, curve: SampledCurve, c0: number, c1: number, near: number): number {
  const run = (scratch = arc(curve, c0, c1, scratch));
  const last = c1 - c0;
  let worst = 0;
  let u = 0, du = 0;
  for (let i = 0; i <= last; i++) {
    const x = run[2 * i]!, y = run[2 * i + 1]!;
    // From the last parameter moved on by the last step: two Newton steps then land (any point of the cubic gives
    // an upper bound of the distance, so a step short only overstates it).
    const from = u;
    u = Math.min(1, u + du);
    for (let step = 0; step < 2; step++) u = newtonStep(segments, at, x, y, u, jet);
    du = u - from;
    let d = distanceAt(segments, at, u, x, y);
    if (d > near) {
      for (let k = 0; k <= SEARCH; k++) {
        let s = k / SEARCH;
        for (let step = 0; step < 3; step++) s = newtonStep(segments, at, x, y, s, jet);
        const e = distanceAt(segments, at, s, x, y);
        if (e < d) {
          d = e;
          u = s;
        }
      }
      if (d > near) return d;
    }
    if (d > worst) worst = d;
  }
  const m = 2 * last + 2;
  let j = 0;
  for (let k = 0; k <= m; k++) {
    cubicPoint(segments, at, k / m, point);
    const x = point[0]!, y = point[1]!;
    let d = last > 0 ? along(run, j, x, y) : distance(x - run[0]!, y - run[1]!);
    while (j + 1 < last) {
      const next = along(run, j + 1, x, y);
      if (next > d) break;
      d = next;
      j++;
    }
    if (d > near) for (let s = 0; s < last; s++) d = Math.min(d, along(run, s, x, y));
    if (d > near) return d;
    if (d > worst) worst = d;
  }
  return worst;
}

const along = (run: Float64Array, s: number, x: number, y: number): number =>
  segmentDistance(x, y, run[2 * s]!, run[2 * s + 1]!, run[2 * s + 2]!, run[2 * s + 3]!);

function distanceAt(segments: ArrayLike<number>, at: number, u: number, x: number, y: number): number {
  cubicPoint(segments, at, u, point);
  return distance(point[0]! - x, point[1]! - y);
}
