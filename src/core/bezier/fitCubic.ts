import { cubicPoint, distance, newtonStep, segmentDistance } from './cubic';
import { MAX_LAWSON_ROUNDS, MAX_MINIMAX_EVALUATIONS } from '../budgets';
import { lawsonCubic, minimaxCubic, placeWeighted } from './minimaxCubic';
import { lastIndex, sx, sy, tangent, type SampledCurve } from './sampledCurve';

/** Points the least squares and the parameter correction work on; the check still sees every sample. */
const FIT_SAMPLES = 48;
const ROUNDS = 4;
const CHECK_SAMPLES = 160;
/** Least squares this close to the target is refined by minimax; farther off, the refinement rarely gets there. */
const MINIMAX_GATE = 3;
/** The minimax works on fewer samples than the check: it stops with this margin under the target. */
const MINIMAX_ENOUGH = 0.85;

const jet = new Float64Array(6);
const point = new Float64Array(2);
const mid = new Float64Array(2);
const t0 = new Float64Array(2);
const t1 = new Float64Array(2);

/**
 * One cubic from sample i0 to i1, its ends on the samples: first Schneider's (Graphics Gems I), end tangents along
 * the curve's one-sided tangents, their lengths by least squares at chord-length parameters, then Newton parameter
 * correction and again; then the two control points free, by least squares with parameter correction and, where
 * that comes near the target, by minimax. Returns the cubic and its error at the samples (each sample's distance to
 * the cubic and each chord's midpoint's), Infinity when the parameters run backwards (a loop); it stops early below
 * `target`.
 */
export function fitCubic(curve: SampledCurve, i0: number, i1: number, target: number): { cubic: Float64Array; error: number } {
  const k = i1 - i0;
  if (k < 1 || (curve.closed ? k > curve.count : i1 > lastIndex(curve))) throw new RangeError(`fitCubic: bad range ${i0} … ${i1}.`);
  const J = Math.min(k, FIT_SAMPLES);
  const at = Int32Array.from({ length: J + 1 }, (_, j) => i0 + Math.round((j * k) / J));
  const u = new Float64Array(J + 1);
  for (let j = 1; j <= J; j++) u[j] = u[j - 1]! + Math.hypot(sx(curve, at[j]!) - sx(curve, at[j - 1]!), sy(curve, at[j]!) - sy(curve, at[j - 1]!));
  const chord = u[J]!;
  const x0 = sx(curve, i0), y0 = sy(curve, i0), x3 = sx(curve, i1), y3 = sy(curve, i1);
  const cubic = Float64Array.of(x0, y0, x0, y0, x3, y3, x3, y3);
  if (chord === 0) return { cubic, error: 0 };
  for (let j = 1; j <= J; j++) u[j]! /= chord;
  const chordU = u.slice();
  tangent(curve, i0, 1, t0);
  tangent(curve, i1, -1, t1);
  let best = { cubic: cubic.slice(), error: Infinity };
  let samples: Float64Array | null = null;
  // Tangents along the curve first (smooth joins, cheap); then free controls, which reach much further where the
  // curve is rough: the tolerance is on distance only.
  for (const free of [false, true]) {
    for (let j = 1; j <= J; j++) u[j] = chordU[j]!;
    for (let round = 0; round < ROUNDS; round++) {
      if (free) placeWeighted(cubic, (samples ??= samplesAt(curve, at)), u, null);
      else place(cubic, curve, at, u, chord);
      const error = checkError(curve, cubic, at, u, free ? MINIMAX_GATE * target : Math.min(best.error, target));
      if (error < best.error || (round === 0 && !free)) best = { cubic: cubic.slice(), error };
      if (best.error <= target) return best;
      for (let j = 1; j < J; j++) u[j] = newtonStep(cubic, 0, sx(curve, at[j]!), sy(curve, at[j]!), u[j]!, jet);
    }
  }
  // Least squares spreads the error; the free cubic with the smallest largest distance reaches further. Only
  // tried where least squares came near: far off, it would not reach the target either.
  if (!(best.error <= MINIMAX_GATE * target)) return best;
  cubic.set(best.cubic);
  for (let j = 1; j <= J; j++) u[j] = chordU[j]!;
  for (let round = 0; round < 2; round++) for (let j = 1; j < J; j++) u[j] = newtonStep(cubic, 0, sx(curve, at[j]!), sy(curve, at[j]!), u[j]!, jet);
  // Lawson's rounds get near the minimax cheaply; Nelder–Mead then polishes what they leave.
  const lawson = lawsonCubic(cubic, curve, at, u, MAX_LAWSON_ROUNDS, MINIMAX_ENOUGH * target);
  const polished = lawson <= MINIMAX_ENOUGH * target ? lawson : minimaxCubic(cubic, curve, at, u, MAX_MINIMAX_EVALUATIONS, MINIMAX_ENOUGH * target);
  if (Number.isFinite(Math.min(lawson, polished))) {
    const error = checkError(curve, cubic, at, u, best.error);
    if (error < best.error) best = { cubic: cubic.slice(), error };
  }
  return best;
}

/** The two control points at the tangent lengths that fit the samples best at parameters u (a 2 × 2 solve). */
function place(cubic: Float64Array, curve: SampledCurve, at: Int32Array, u: Float64Array, chord: number): void {
  const x0 = cubic[0]!, y0 = cubic[1]!, x3 = cubic[6]!, y3 = cubic[7]!;
  let c00 = 0, c01 = 0, c11 = 0, r0 = 0, r1 = 0;
  for (let j = 0; j < at.length; j++) {
    const s = u[j]!, v = 1 - s;
    const b1 = 3 * v * v * s, b2 = 3 * v * s * s, e0 = v * v * v + b1, e3 = b2 + s * s * s;
    const a1x = t0[0]! * b1, a1y = t0[1]! * b1, a2x = t1[0]! * b2, a2y = t1[1]! * b2;
    const rx = sx(curve, at[j]!) - e0 * x0 - e3 * x3, ry = sy(curve, at[j]!) - e0 * y0 - e3 * y3;
    c00 += a1x * a1x + a1y * a1y;
    c01 += a1x * a2x + a1y * a2y;
    c11 += a2x * a2x + a2y * a2y;
    r0 += rx * a1x + ry * a1y;
    r1 += rx * a2x + ry * a2y;
  }
  const det = c00 * c11 - c01 * c01;
  let alpha1 = det !== 0 ? (r0 * c11 - r1 * c01) / det : 0;
  let alpha2 = det !== 0 ? (c00 * r1 - c01 * r0) / det : 0;
  const floor = 1e-6 * chord;
  if (!(alpha1 > floor && alpha2 > floor && Math.abs(det) > 1e-12 * (c00 * c11 + 1e-300))) alpha1 = alpha2 = chord / 3;
  cubic[2] = x0 + alpha1 * t0[0]!;
  cubic[3] = y0 + alpha1 * t0[1]!;
  cubic[4] = x3 + alpha2 * t1[0]!;
  cubic[5] = y3 + alpha2 * t1[1]!;
}

/**
 * The cubic's error at up to CHECK_SAMPLES samples of its range: each one's distance to the cubic's point at its
 * parameter (interpolated from the fitted ones, then two Newton steps) and, where every sample is checked, each
 * chord's distance to the cubic between its ends' parameters. The final check (pathError) sees every sample at a
 * finer level; this one only steers the fit. Gives up (Infinity) once past `give` or where the parameters run backwards.
 */
function checkError(curve: SampledCurve, cubic: Float64Array, at: Int32Array, u: Float64Array, give: number): number {
  const i0 = at[0]!, k = at[at.length - 1]! - i0;
  const Q = Math.min(k, CHECK_SAMPLES);
  let worst = 0;
  let previous = 0;
  let px = cubic[0]!, py = cubic[1]!;
  let j = 0;
  for (let q = 1; q <= Q; q++) {
    const i = i0 + Math.round((q * k) / Q);
    while (j + 2 < at.length && at[j + 1]! < i) j++;
    const a = at[j]!, b = at[j + 1]!;
    let s = u[j]! + ((u[j + 1]! - u[j]!) * (i - a)) / (b - a);
    const k2 = curve.closed ? 2 * (((i % curve.count) + curve.count) % curve.count) : 2 * i;
    const x = curve.xy[k2]!, y = curve.xy[k2 + 1]!;
    if (q < Q) for (let step = 0; step < 2; step++) s = newtonStep(cubic, 0, x, y, s, jet);
    else s = 1;
    if (s < previous) return Infinity;
    cubicPoint(cubic, 0, s, point);
    let error = distance(point[0]! - x, point[1]! - y);
    if (Q === k) {
      cubicPoint(cubic, 0, (previous + s) / 2, mid);
      error = Math.max(error, segmentDistance(mid[0]!, mid[1]!, px, py, x, y));
    }
    if (error > worst) worst = error;
    if (worst > give) return Infinity;
    previous = s;
    px = x;
    py = y;
  }
  return worst;
}

/** The curve's samples at indices `at`, as interleaved x, y. */
function samplesAt(curve: SampledCurve, at: Int32Array): Float64Array {
  const xy = new Float64Array(2 * at.length);
  for (let j = 0; j < at.length; j++) {
    xy[2 * j] = sx(curve, at[j]!);
    xy[2 * j + 1] = sy(curve, at[j]!);
  }
  return xy;
}
