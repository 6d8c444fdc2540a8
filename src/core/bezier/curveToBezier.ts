import { curvePoints, type Ends } from '../curve';
import { MAX_BEZIER_CHECK_POINTS } from '../budgets';
import { checkBoolean, checkFinite } from '../internal/limits';
import { maskInfo } from '../maskInfo';
import { checkMask } from '../support';
import type { CheckedMask, Mask, Points } from '../types';
import { bsplineFormOf, splineToCubics } from './bsplineForm';
import { bisect, fitPath, perSpanPieces, type Piece } from './fitPath';
import { pieceError } from './pathError';
import { cubicPoint, distance } from './cubic';
import { lastIndex, sx, sy, type SampledCurve } from './sampledCurve';

export interface BezierOptions {
  readonly closed: boolean;
  /** Open curves only; 'free' when left out. */
  readonly ends?: Ends;
  /** The largest distance, in design units, between the path and the curve; needed where the curve is fitted. */
  readonly tolerance?: number;
  /** Fit each integer span on its own (halving until each piece fits): the count the default never exceeds. */
  readonly perSpan?: boolean;
}

/** A curve as cubic Béziers. */
export interface BezierPath {
  /** 8 numbers per cubic (start, first control, second control, end), each cubic starting where the last ended. */
  readonly segments: Float64Array;
  /** The path is the curve itself (φ a B-spline of degree ≤ 3), not a fit to it. */
  readonly exact: boolean;
  /** The two-sided distance between the path and the exact curve, measured, in design units. */
  readonly maxError: number;
}

/** Fitting samples at most this far apart (a share of the tolerance), checking samples at most this far. */
const FIT_SPACING = 1;
const CHECK_SPACING = 0.25;
/** The fit aims under the tolerance, so that the check, which sees more, rarely refuses a piece. */
const FIT_TARGET = 0.95;
/** Samples per span at least: the least squares needs points between a piece's ends. */
const MIN_SPAN_SAMPLES = 8;
const REPAIR_ROUNDS = 4;

/**
 * The curve as cubic Béziers (§ "Curves out" in docs/math.md). Exact where φ is the B-spline B_N, N = 1, 2, 3
 * (decided from the mask's numbers): one cubic per integer span, degree-elevated below 3. Fitted otherwise,
 * within options.tolerance of the exact limit points: few cubics, never more than fitting each span alone would
 * give, and maxError measured against exact points at most a quarter of the tolerance apart. Throws a RangeError
 * naming what is wrong: the points, the options, a scheme without a continuous limit, a tolerance too small to check.
 */
export function curveToBezier(points: Points, given: Mask, options: BezierOptions): BezierPath {
  const mask = checkMask(given);
  checkBoolean(options.closed, 'options.closed');
  const { closed, tolerance } = options;
  const ends = closed ? 'free' : options.ends ?? 'free';
  const spline = bsplineFormOf(points, mask, { closed, ends });
  if (spline !== null && spline.degree <= 3) {
    const segments = splineToCubics(spline);
    const density = densityAtLeast(mask.dilation, 16);
    const check = sampled(points, mask, { closed, ends }, density.level);
    return { segments, exact: true, maxError: parametricError(segments, check, density.value) };
  }
  if (tolerance === undefined) throw new RangeError('options.tolerance is needed: this curve is not a B-spline of degree ≤ 3, so it is fitted.');
  checkFinite(tolerance, 'options.tolerance');
  if (!(tolerance > 0)) throw new RangeError(`options.tolerance must be > 0, got ${tolerance}.`);
  if (maskInfo(mask).converges !== true) throw new RangeError('mask: the scheme is not shown to converge to a continuous curve, so there is no path to fit.');
  const start = densityAtLeast(mask.dilation, MIN_SPAN_SAMPLES).level;
  const fitLevel = levelFor(points, mask, { closed, ends }, FIT_SPACING * tolerance, start, tolerance);
  const checkLevel = levelFor(points, mask, { closed, ends }, CHECK_SPACING * tolerance, fitLevel.level + 1, tolerance);
  const ratio = mask.dilation ** (checkLevel.level - fitLevel.level);
  const fitDensity = mask.dilation ** fitLevel.level;
  const target = FIT_TARGET * tolerance;
  const check = (piece: Piece): number => errorOf(piece, checkLevel.curve, ratio, tolerance);
  const spans = Math.ceil(lastIndex(fitLevel.curve) / fitDensity);
  let cover = options.perSpan === true ? null : repaired(fitLevel.curve, fitPath(fitLevel.curve, target, fitDensity), target, check);
  if (cover === null || cover.pieces.length > spans) {
    // Stops (null) once it has as many pieces as the cover: repairs only add to it, so it cannot then win.
    const alone = perSpanPieces(fitLevel.curve, target, fitDensity, cover === null ? Infinity : cover.pieces.length);
    if (alone !== null) {
      const fixed = repaired(fitLevel.curve, alone, target, check);
      if (cover === null || fixed.pieces.length < cover.pieces.length) cover = fixed;
    }
  }
  if (cover === null) throw new RangeError('curveToBezier: no cover of the curve was found.');
  const segments = new Float64Array(8 * cover.pieces.length);
  cover.pieces.forEach((piece, k) => segments.set(piece.cubic, 8 * k));
  return { segments, exact: false, maxError: Math.max(0, ...cover.errors) };
}

/** The pieces with each that the finer check refuses halved, at a halved target each round, and their errors. */
function repaired(curve: SampledCurve, start: Piece[], target: number, check: (piece: Piece) => number): { pieces: Piece[]; errors: number[] } {
  const tolerance = target / FIT_TARGET;
  let pieces = start;
  let errors = pieces.map(check);
  for (let round = 1; round <= REPAIR_ROUNDS && errors.some((e) => e > tolerance); round++) {
    const next: Piece[] = [];
    const nextErrors: number[] = [];
    pieces.forEach((piece, k) => {
      if (errors[k]! <= tolerance) {
        next.push(piece);
        nextErrors.push(errors[k]!);
        return;
      }
      const parts: Piece[] = [];
      bisect(curve, piece.i0, piece.i1, target * 0.5 ** round, parts);
      next.push(...parts);
      nextErrors.push(...parts.map(check));
    });
    pieces = next;
    errors = nextErrors;
  }
  return { pieces, errors };
}

/** The largest distance between cubic s at u = g/D and the exact point at the same parameter, s + g/D: the spans share it. */
function parametricError(segments: Float64Array, check: SampledCurve, D: number): number {
  const point = new Float64Array(2);
  let worst = 0;
  for (let s = 0; s < segments.length / 8; s++) {
    for (let g = 0; g <= D; g++) {
      cubicPoint(segments, 8 * s, g / D, point);
      worst = Math.max(worst, Math.hypot(point[0]! - sx(check, s * D + g), point[1]! - sy(check, s * D + g)));
    }
  }
  return worst;
}

function errorOf(piece: Piece, check: SampledCurve, ratio: number, tolerance: number): number {
  return pieceError(piece.cubic, 0, check, piece.i0 * ratio, piece.i1 * ratio, tolerance);
}

function densityAtLeast(M: number, least: number): { level: number; value: number } {
  let level = 0;
  while (M ** level < least) level++;
  return { level, value: M ** level };
}

function sampled(points: Points, mask: CheckedMask, options: { closed: boolean; ends: Ends }, level: number): SampledCurve {
  const xy = curvePoints(points, mask, level, options);
  return { xy, count: xy.length / 2, closed: options.closed };
}

/** The first level from `from` whose exact points lie at most `spacing` apart, and those points. */
function levelFor(points: Points, mask: CheckedMask, options: { closed: boolean; ends: Ends }, spacing: number, from: number, asked: number): { level: number; curve: SampledCurve } {
  let level = from;
  for (let tries = 0; ; tries++) {
    const curve = sampled(points, mask, options, level);
    const widest = widestGap(curve);
    if (widest <= spacing) return { level, curve };
    // Each level divides the gaps by about M: jump to the level that should do, then step.
    const jump = tries === 0 ? Math.max(1, Math.ceil(Math.log(widest / spacing) / Math.log(mask.dilation))) : 1;
    if (curve.count * mask.dilation ** jump > MAX_BEZIER_CHECK_POINTS) {
      throw new RangeError(`options.tolerance: ${Number(asked.toPrecision(3))} is too small to check on this curve (its exact points would pass ${MAX_BEZIER_CHECK_POINTS}); raise it.`);
    }
    level += jump;
  }
}

function widestGap(curve: SampledCurve): number {
  let widest = 0;
  const last = curve.closed ? curve.count : curve.count - 1;
  for (let i = 0; i < last; i++) widest = Math.max(widest, distance(sx(curve, i + 1) - sx(curve, i), sy(curve, i + 1) - sy(curve, i)));
  return widest;
}
