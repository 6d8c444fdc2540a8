import { MAX_FIT_CHECK_POINTS, MAX_FIT_ITERATIONS, MAX_FIT_ROWS, MAX_FIT_SAMPLES, MAX_FIT_SOLVE_POINTS } from '../budgets';
import { curvePoints, minimumPoints, type Ends } from '../curve';
import { interpolationMask } from '../openCurveEPI';
import { checkBoolean, checkInteger, checkPointArray } from '../internal/limits';
import type { Mask } from '../types';
import { curveBasis, type CurveBasis } from './basis';
import { polylineDistance } from './polylineDistance';
import { choleskySolve } from './solve';

export interface FitPolygonOptions {
  readonly closed: boolean;
  /** Open curves only; 'free' when left out. */
  readonly ends?: Ends;
  /** Parameter-correction rounds after the first solve (0: none); 8 when left out. */
  readonly iterations?: number;
  /**
   * Where each target point lies on the curve, as a fraction of its parameter range in [0, 1] (closed: [0, 1)).
   * Left out, chord length is the first guess.
   */
  readonly parameters?: Float64Array;
}

export interface PolygonFit {
  /** The n control points, interleaved x, y. */
  readonly points: Float64Array;
  /** The two-sided distance between the target polyline and the fitted limit curve, sampled finer than either's spacing matters. */
  readonly maxError: number;
  /** The root mean square distance of the target points to their fitted curve points, at the last parameters. */
  readonly rms: number;
  /** The rounds of parameter correction run. */
  readonly iterations: number;
}

// MAX_FIT_SAMPLES: more target points only slow the least squares (the error is measured on all of them).
/** The weight of the tangential error in the squared-distance rounds (the normal's is 1). */
const SLIDE = 1e-5;

/** The smallest level whose points per unit reach `density`, within `cap` points. */
function levelFor(n: number, M: number, density: number, cap: number): number {
  let level = 0;
  while (M ** level < density && (n + 1) * M ** (level + 1) <= cap) level++;
  return level;
}

/** Every k-th target point, at most MAX_FIT_SAMPLES of them, with the first and last. */
function fitSamples(count: number): Int32Array {
  const step = Math.max(1, Math.ceil(count / MAX_FIT_SAMPLES));
  const picks: number[] = [];
  for (let k = 0; k < count; k += step) picks.push(k);
  if (picks[picks.length - 1] !== count - 1) picks.push(count - 1);
  return Int32Array.from(picks);
}

/** Chord-length parameters in [0, 1] of the target's points (a closed target's closing chord counts). */
function chordParameters(target: Float64Array, closed: boolean): Float64Array {
  const count = target.length / 2;
  const out = new Float64Array(count);
  let length = 0;
  for (let k = 1; k < count; k++) {
    length += Math.hypot(target[2 * k]! - target[2 * k - 2]!, target[2 * k + 1]! - target[2 * k - 1]!);
    out[k] = length;
  }
  const total = length + (closed ? Math.hypot(target[0]! - target[2 * count - 2]!, target[1]! - target[2 * count - 1]!) : 0);
  for (let k = 0; k < count; k++) out[k] = total > 0 ? out[k]! / total : k / Math.max(1, count - 1);
  return out;
}

/**
 * The least-squares control points for target points at model parameters u (in drawn-point units). With
 * `frames` (a unit tangent per target point) the squared distance is weighed along the normal fully and along
 * the tangent by SLIDE: the squared-distance minimisation of Pottmann and Wang, which lets the curve slide
 * along itself instead of dragging the parameters, and converges in a few rounds where plain point distance
 * takes hundreds.
 */
function solve(basis: CurveBasis, target: Float64Array, picks: Int32Array, u: Float64Array, frames?: Float64Array): Float64Array {
  const { n, rows, closed, values, columns } = basis;
  const size = 2 * n;
  const G = new Float64Array(size * size);
  const rhs = new Float64Array(size);
  const w = new Float64Array(n);
  const touched: number[] = [];
  for (let s = 0; s < picks.length; s++) {
    const k = picks[s]!;
    const i = Math.min(Math.floor(u[s]!), closed ? rows - 1 : rows - 2);
    const f = u[s]! - i;
    const next = closed ? (i + 1) % rows : i + 1;
    touched.length = 0;
    for (const j of columns[i]!) {
      w[j] = w[j]! + (1 - f) * values[i * n + j]!;
      touched.push(j);
    }
    for (const j of columns[next]!) {
      if (!touched.includes(j)) touched.push(j);
      w[j] = w[j]! + f * values[next * n + j]!;
    }
    // The 2 × 2 weight of this point's error: the identity, or n nᵀ + SLIDE t tᵀ.
    let wxx = 1, wxy = 0, wyy = 1;
    // An open curve's end points are held to the target's ends in full, not only across the curve.
    const end = !closed && (s === 0 || s === picks.length - 1);
    if (frames !== undefined && !end) {
      const tx = frames[2 * s]!;
      const ty = frames[2 * s + 1]!;
      wxx = ty * ty + SLIDE * tx * tx;
      wyy = tx * tx + SLIDE * ty * ty;
      wxy = (SLIDE - 1) * tx * ty;
    }
    const x = target[2 * k]!;
    const y = target[2 * k + 1]!;
    const gx = wxx * x + wxy * y;
    const gy = wxy * x + wyy * y;
    for (const a of touched) {
      const wa = w[a]!;
      rhs[2 * a] = rhs[2 * a]! + wa * gx;
      rhs[2 * a + 1] = rhs[2 * a + 1]! + wa * gy;
      for (const b of touched) {
        const ab = wa * w[b]!;
        const row = 2 * a * size + 2 * b;
        G[row] = G[row]! + ab * wxx;
        G[row + 1] = G[row + 1]! + ab * wxy;
        G[row + size] = G[row + size]! + ab * wxy;
        G[row + size + 1] = G[row + size + 1]! + ab * wyy;
      }
    }
    for (const j of touched) w[j] = 0;
  }
  // A faint second-difference penalty keeps a point that no target point reaches in line with its neighbours.
  let trace = 0;
  for (let j = 0; j < size; j++) trace += G[j * size + j]!;
  const mu = (1e-12 * trace) / size;
  const first = closed ? 0 : 1;
  const last = closed ? n : n - 1;
  const c = [1, -2, 1];
  for (let j = first; j < last; j++) {
    const idx = [(j - 1 + n) % n, j, (j + 1) % n];
    for (let a = 0; a < 3; a++) {
      for (let b = 0; b < 3; b++) {
        for (let d = 0; d < 2; d++) {
          const at = (2 * idx[a]! + d) * size + 2 * idx[b]! + d;
          G[at] = G[at]! + mu * c[a]! * c[b]!;
        }
      }
    }
  }
  choleskySolve(G, size, [rhs]);
  return rhs;
}

/** The unit tangent of the model curve at each parameter: its segment's direction. */
function tangents(curve: Float64Array, closed: boolean, u: Float64Array): Float64Array {
  const rows = curve.length / 2;
  const out = new Float64Array(2 * u.length);
  for (let s = 0; s < u.length; s++) {
    const i = Math.min(Math.floor(u[s]!), closed ? rows - 1 : rows - 2);
    const a = 2 * i;
    const b = 2 * ((i + 1) % rows);
    const dx = curve[b]! - curve[a]!;
    const dy = curve[b + 1]! - curve[a + 1]!;
    const length = Math.hypot(dx, dy);
    out[2 * s] = length > 0 ? dx / length : 1;
    out[2 * s + 1] = length > 0 ? dy / length : 0;
  }
  return out;
}

const window = (basis: CurveBasis): number => Math.max(8, 2 * basis.density);

/** Moves each parameter to the nearest point of the model curve near it; returns the sum of squared distances. */
function reproject(curve: Float64Array, closed: boolean, window: number, target: Float64Array, picks: Int32Array, u: Float64Array): number {
  const rows = curve.length / 2;
  const segments = closed ? rows : rows - 1;
  let sum = 0;
  for (let s = 0; s < picks.length; s++) {
    const k = picks[s]!;
    const px = target[2 * k]!;
    const py = target[2 * k + 1]!;
    const at = Math.floor(u[s]!);
    // An open curve's ends stay on the target's ends: projected freely, the curve's end spans would pass the
    // target's ends and fly off where no target point pulls them back.
    if (!closed && (s === 0 || s === picks.length - 1)) {
      const end = s === 0 ? 0 : rows - 1;
      u[s] = end;
      sum += (curve[2 * end]! - px) ** 2 + (curve[2 * end + 1]! - py) ** 2;
      continue;
    }
    let best = Infinity;
    let bestU = u[s]!;
    const from = closed ? at - window : Math.max(0, at - window);
    const to = closed ? at + window : Math.min(segments - 1, at + window);
    for (let q = from; q <= to; q++) {
      const seg = ((q % segments) + segments) % segments;
      const a = 2 * seg;
      const b = 2 * ((seg + 1) % rows);
      const dx = curve[b]! - curve[a]!;
      const dy = curve[b + 1]! - curve[a + 1]!;
      const len2 = dx * dx + dy * dy;
      let t = len2 > 0 ? ((px - curve[a]!) * dx + (py - curve[a + 1]!) * dy) / len2 : 0;
      t = t < 0 ? 0 : t > 1 ? 1 : t;
      const ex = curve[a]! + t * dx - px;
      const ey = curve[a + 1]! + t * dy - py;
      const d2 = ex * ex + ey * ey;
      if (d2 < best) {
        best = d2;
        bestU = seg + t;
      }
    }
    u[s] = bestU;
    sum += best;
  }
  return sum;
}

/**
 * The n control points whose limit curve under `mask` comes closest to the target polyline (x, y interleaved):
 * least squares in the control points, since the limit curve is linear in them (its basis functions at the
 * drawn parameters, curveBasis), then rounds of parameter correction, each moving every target point's
 * parameter to the nearest point of the fitted curve and solving again. The error is measured two-sided
 * against the target at a finer level. Throws a RangeError naming the parameter when an input is invalid.
 */
export function fitControlPolygon(target: Float64Array, n: number, mask: Mask, options: FitPolygonOptions): PolygonFit {
  checkBoolean(options.closed, 'options.closed');
  const { closed, ends = 'free', iterations = 8, parameters } = options;
  const count = checkPointArray(target, 2, 'target');
  const drawn = !closed && ends === 'interpolate' ? interpolationMask(mask) : mask;
  checkInteger(n, 'n', minimumPoints(drawn, closed), MAX_FIT_SOLVE_POINTS);
  checkInteger(iterations, 'options.iterations', 0, MAX_FIT_ITERATIONS);
  if (parameters !== undefined && parameters.length !== count) throw new RangeError(`options.parameters must have one value per target point (${count}), got ${parameters.length}.`);
  const level = levelFor(n, mask.dilation, 64, MAX_FIT_ROWS);
  const basis = curveBasis(n, mask, level, { closed, ends });
  const { rows } = basis;
  const span = closed ? rows : rows - 1;
  const picks = fitSamples(count);
  const fractions = parameters ?? chordParameters(target, closed);
  const u = Float64Array.from(picks, (k) => Math.min(span, Math.max(0, fractions[k]! * span)));
  let points = solve(basis, target, picks, u);
  let curve = curveFromBasis(basis, points);
  let sum = reproject(curve, closed, window(basis), target, picks, u);
  let rounds = 0;
  while (rounds < iterations) {
    const next = solve(basis, target, picks, u, tangents(curve, closed, u));
    const nextCurve = curveFromBasis(basis, next);
    const nextU = u.slice();
    const nextSum = reproject(nextCurve, closed, window(basis), target, picks, nextU);
    rounds++;
    if (!(nextSum < sum)) break;
    const settled = nextSum > sum * (1 - 1e-6);
    [points, curve, sum] = [next, nextCurve, nextSum];
    u.set(nextU);
    if (settled) break;
  }
  const maxError = limitCurveDistance(target, points, mask, { closed, ends });
  return { points, maxError, rms: Math.sqrt(sum / picks.length), iterations: rounds };
}

/** The model curve B·P at the drawn parameters. */
function curveFromBasis(basis: CurveBasis, points: Float64Array): Float64Array {
  const { n, rows, values, columns } = basis;
  const out = new Float64Array(2 * rows);
  for (let r = 0; r < rows; r++) {
    let x = 0, y = 0;
    for (const j of columns[r]!) {
      x += values[r * n + j]! * points[2 * j]!;
      y += values[r * n + j]! * points[2 * j + 1]!;
    }
    out[2 * r] = x;
    out[2 * r + 1] = y;
  }
  return out;
}

/**
 * The two-sided distance between a target polyline (closed with the curve) and the limit curve of `points`,
 * drawn at 256 points per span or more (within 2^16 points): the measure of a fit, for any scheme.
 */
export function limitCurveDistance(target: Float64Array, points: Float64Array, mask: Mask, options: { readonly closed: boolean; readonly ends?: Ends }): number {
  checkPointArray(target, 1, 'target');
  const n = points.length / 2;
  const level = levelFor(n, mask.dilation, 256, MAX_FIT_CHECK_POINTS);
  const curve = curvePoints(points, mask, level, { closed: options.closed, ends: options.ends ?? 'free' });
  return polylineDistance(target, options.closed, curve, options.closed);
}
