import { cubicPoint, distance, newtonStep } from './cubic';
import { sx, sy, type SampledCurve } from './sampledCurve';

const jet = new Float64Array(6);
const point = new Float64Array(2);

/**
 * The largest distance from the points xy[1 … J−1] (J + 1 in all) to the cubic, each from its parameter in
 * `from` by Newton steps (written to `to`): an upper bound of the one-sided distance, since each is the distance
 * to a point of the cubic. Gives up (Infinity) past `give` or where the parameters run backwards (a loop).
 */
function farthest(cubic: Float64Array, xy: Float64Array, from: Float64Array, to: Float64Array, give: number): number {
  const last = xy.length / 2 - 1;
  let worst = 0;
  let previous = 0;
  to[0] = 0;
  to[last] = 1;
  for (let j = 1; j < last; j++) {
    const x = xy[2 * j]!, y = xy[2 * j + 1]!;
    let s = from[j]!;
    for (let step = 0; step < 3; step++) s = newtonStep(cubic, 0, x, y, s, jet);
    if (s < previous) return Infinity;
    cubicPoint(cubic, 0, s, point);
    const d = distance(point[0]! - x, point[1]! - y);
    if (d > worst) worst = d;
    if (worst > give) return Infinity;
    to[j] = s;
    previous = s;
  }
  return worst;
}

/**
 * Nelder–Mead from x0 with first steps `step`, at most `evaluations` calls of f, until the simplex is narrower
 * than `stop` or a value reaches `enough`. f keeps whatever it needs of its best call; this only steers.
 */
function nelderMead(f: (x: Float64Array, give: number) => number, x0: Float64Array, step: Float64Array, evaluations: number, stop: number, enough: number): void {
  const n = x0.length;
  const simplex = Array.from({ length: n + 1 }, (_, i) => {
    const x = x0.slice();
    if (i > 0) x[i - 1]! += step[i - 1]!;
    return x;
  });
  const values = simplex.map((x) => f(x, Infinity));
  const centre = new Float64Array(n), r = new Float64Array(n), e = new Float64Array(n), k = new Float64Array(n);
  for (let calls = n + 1; calls < evaluations; ) {
    const order = values.map((_, i) => i).sort((a, b) => values[a]! - values[b]!);
    const sorted = order.map((i) => simplex[i]!), sortedValues = order.map((i) => values[i]!);
    simplex.splice(0, n + 1, ...sorted);
    values.splice(0, n + 1, ...sortedValues);
    const worst = simplex[n]!;
    centre.fill(0);
    for (let i = 0; i < n; i++) for (let d = 0; d < n; d++) centre[d]! += simplex[i]![d]! / n;
    for (let d = 0; d < n; d++) r[d] = 2 * centre[d]! - worst[d]!;
    // Past the worst vertex, a trial is only ever refused: its evaluation stops there.
    const fr = f(r, values[n]!);
    calls++;
    if (fr < values[0]!) {
      for (let d = 0; d < n; d++) e[d] = 3 * centre[d]! - 2 * worst[d]!;
      const fe = f(e, fr);
      calls++;
      simplex[n] = (fe < fr ? e : r).slice();
      values[n] = Math.min(fe, fr);
    } else if (fr < values[n - 1]!) {
      simplex[n] = r.slice();
      values[n] = fr;
    } else {
      for (let d = 0; d < n; d++) k[d] = (centre[d]! + worst[d]!) / 2;
      const fk = f(k, values[n]!);
      calls++;
      if (fk < values[n]!) {
        simplex[n] = k.slice();
        values[n] = fk;
      } else {
        for (let i = 1; i <= n; i++) {
          for (let d = 0; d < n; d++) simplex[i]![d] = (simplex[i]![d]! + simplex[0]![d]!) / 2;
          values[i] = f(simplex[i]!, Infinity);
          calls++;
        }
      }
    }
    let spread = 0;
    for (let i = 1; i <= n; i++) for (let d = 0; d < n; d++) spread = Math.max(spread, Math.abs(simplex[i]![d]! - simplex[0]![d]!));
    if (spread < stop || Math.min(...values) <= enough) return;
  }
}

/**
 * The cubic with the same ends whose largest distance to the samples is smallest: Nelder–Mead on its two control
 * points, from those in `cubic`, stopping once under `enough`; the parameters `u` are warm-started and refined as
 * it goes. The cubic and u are updated to the best found; returns its distance. A minimax fit reaches much further
 * than least squares where the curve bends unevenly.
 */
export function minimaxCubic(cubic: Float64Array, curve: SampledCurve, at: Int32Array, u: Float64Array, evaluations: number, enough: number): number {
  const chord = Math.hypot(cubic[6]! - cubic[0]!, cubic[7]! - cubic[1]!);
  const trial = cubic.slice();
  const scratch = new Float64Array(u.length);
  const xy = new Float64Array(2 * at.length);
  for (let j = 0; j < at.length; j++) {
    xy[2 * j] = sx(curve, at[j]!);
    xy[2 * j + 1] = sy(curve, at[j]!);
  }
  const bestU = u.slice();
  let bestError = Infinity;
  const f = (x: Float64Array, give: number): number => {
    trial.set(x, 2);
    const error = farthest(trial, xy, bestU, scratch, give);
    if (error < bestError) {
      bestError = error;
      bestU.set(scratch);
      cubic.set(trial);
    }
    return error;
  };
  const start = cubic.slice(2, 6);
  nelderMead(f, start, new Float64Array(start.length).fill(chord * 0.05), evaluations, 1e-9 * chord, enough);
  u.set(bestU);
  return bestError;
}

/**
 * Lawson's iteration towards the minimax cubic with the same ends: weighted least squares for the two control
 * points, each sample's weight multiplied by its distance after each round (with a Newton parameter correction),
 * so that the largest distances pull hardest. Much cheaper per round than a Nelder–Mead trial; the cubic and u are
 * updated to the best round. Returns its largest distance (Infinity where the parameters ran backwards).
 */
export function lawsonCubic(cubic: Float64Array, curve: SampledCurve, at: Int32Array, u: Float64Array, rounds: number, enough: number): number {
  const J = at.length - 1;
  const xy = new Float64Array(2 * at.length);
  for (let j = 0; j <= J; j++) {
    xy[2 * j] = sx(curve, at[j]!);
    xy[2 * j + 1] = sy(curve, at[j]!);
  }
  const w = new Float64Array(J + 1).fill(1);
  const d = new Float64Array(J + 1);
  const bestCubic = cubic.slice();
  const bestU = u.slice();
  let bestError = Infinity;
  for (let round = 0; round < rounds; round++) {
    placeWeighted(cubic, xy, u, w);
    let worst = 0, sum = 0, previous = 0;
    for (let j = 1; j < J; j++) {
      const x = xy[2 * j]!, y = xy[2 * j + 1]!;
      let s = u[j]!;
      for (let step = 0; step < 2; step++) s = newtonStep(cubic, 0, x, y, s, jet);
      if (s < previous) worst = Infinity;
      previous = u[j] = s;
      cubicPoint(cubic, 0, s, point);
      d[j] = distance(point[0]! - x, point[1]! - y);
      worst = Math.max(worst, d[j]!);
    }
    if (worst < bestError) {
      bestError = worst;
      bestCubic.set(cubic);
      bestU.set(u);
    }
    if (bestError <= enough || !Number.isFinite(worst)) break;
    for (let j = 1; j < J; j++) sum += (w[j] = w[j]! * d[j]!);
    if (!(sum > 0)) break;
    for (let j = 1; j < J; j++) w[j] = (w[j]! * (J - 1)) / sum;
  }
  cubic.set(bestCubic);
  u.set(bestU);
  return bestError;
}

/** The two control points that fit the points xy best at parameters u with weights w (a 2 × 2 solve per coordinate). */
export function placeWeighted(cubic: Float64Array, xy: Float64Array, u: Float64Array, w: Float64Array | null): void {
  const x0 = cubic[0]!, y0 = cubic[1]!, x3 = cubic[6]!, y3 = cubic[7]!;
  let c11 = 0, c12 = 0, c22 = 0, rx1 = 0, rx2 = 0, ry1 = 0, ry2 = 0;
  for (let j = 0; j < u.length; j++) {
    const s = u[j]!, v = 1 - s, weight = w === null ? 1 : w[j]!;
    const b0 = v * v * v, b1 = 3 * v * v * s, b2 = 3 * v * s * s, b3 = s * s * s;
    const rx = xy[2 * j]! - b0 * x0 - b3 * x3, ry = xy[2 * j + 1]! - b0 * y0 - b3 * y3;
    c11 += weight * b1 * b1;
    c12 += weight * b1 * b2;
    c22 += weight * b2 * b2;
    rx1 += weight * b1 * rx;
    rx2 += weight * b2 * rx;
    ry1 += weight * b1 * ry;
    ry2 += weight * b2 * ry;
  }
  const det = c11 * c22 - c12 * c12;
  if (!(Math.abs(det) > 1e-12 * c11 * c22)) return;
  cubic[2] = (rx1 * c22 - rx2 * c12) / det;
  cubic[3] = (ry1 * c22 - ry2 * c12) / det;
  cubic[4] = (c11 * rx2 - c12 * rx1) / det;
  cubic[5] = (c11 * ry2 - c12 * ry1) / det;
}
