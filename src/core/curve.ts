import { integerValues } from './integerValues';
import { convolveRange } from './internal/convolve';
import { checkBoolean, checkFiniteOutput, checkInteger, checkOutputSize, checkPointArray, checkWork, closedOption } from './internal/limits';
import { scratchLength, sequenceLength, subdivideToLevel } from './internal/step';
import { epiControlPolygon, interpolationMask, openCurveEPI } from './openCurveEPI';
import { checkMask, supportLength } from './support';
import type { CurveOptions, Mask, Points } from './types';


/** How an open curve ends: where the basis sums to one ('free'), or through the end points ('interpolate'). */
export type Ends = 'free' | 'interpolate';

/** Every count of a curve drawn at one level, and the parameters its points sample. */
export interface CurveLayout {
  /** Control points. */
  readonly n: number;
  readonly M: number;
  /** The support length of φ: φ lives on [0, L]. */
  readonly L: number;
  readonly level: number;
  readonly closed: boolean;
  /** 'free' for every closed curve: ends are a choice of open curves only. */
  readonly ends: Ends;
  /** Drawn points per unit of the parameter, M^level. */
  readonly density: number;
  /** Whole units of the parameter the curve covers: n closed (one period), n − L + 1 open. */
  readonly spans: number;
  /** Drawn points: n·M^level closed, (n − L + 1)·M^level + 1 open. */
  readonly count: number;
  /**
   * The parameter interval the curve covers; point i lies at domain[0] + i / density. Free and closed curves
   * are γ(t) = Σ P_k φ(t − k) (19), on [0, n) closed (periodic) and on [L − 1, n] open, where the basis
   * sums to one; interpolated ends are Σ P_i b_i(x) on the blending B-basis, x ∈ [0, n − L + 1].
   */
  readonly domain: readonly [number, number];
  /** Index, in the level-`level` control polygon, of the first point's stencil: 0 closed, (L − 1)·M^level open. */
  readonly first: number;
  /** Points in the level-`level` control polygon (20). */
  readonly polygonPoints: number;
  /** Numbers in the largest array curvePoints makes: the cap MAX_VALUES applies to it. */
  readonly values: number;
  /** Numbers of scratch with which curvePoints allocates nothing but its result. */
  readonly scratch: number;
}

/** Fewest control points a curve needs: a closed polygon two, an open one L (one whole span). */
export function minimumPoints(mask: Mask, closed: boolean): number {
  checkMask(mask);
  checkBoolean(closed, 'closed');
  return closed ? 2 : Math.max(2, supportLength(mask));
}

/**
 * The layout of the curve of n control points at `level`: its point count, parameter range and the sizes
 * of the arrays behind it. Throws a RangeError naming the parameter when n, the level or the ends are invalid.
 */
export function curveLayout(n: number, given: Mask, level: number, closed: boolean, ends: Ends = 'free'): CurveLayout {
  checkMask(given);
  checkInteger(level, 'level', 0);
  checkBoolean(closed, 'closed');
  if (ends !== 'free' && ends !== 'interpolate') throw new RangeError(`ends must be 'free' or 'interpolate', got ${String(ends)}.`);
  // Interpolated ends are built on the mask without its zero end coefficients (openCurveEPI).
  const mask = !closed && ends === 'interpolate' ? interpolationMask(given) : given;
  checkCount(n, mask, closed);
  const L = supportLength(mask);
  const M = mask.dilation;
  const density = M ** level;
  const spans = closed ? n : n - L + 1;
  const count = closed ? n * density : spans * density + 1;
  const polygonPoints = sequenceLength(n, mask, level, closed);
  const domain: readonly [number, number] = closed ? [0, n] : ends === 'free' ? [L - 1, n] : [0, spans];
  return {
    n, M, L, level, closed,
    ends: closed ? 'free' : ends,
    density, spans, count, domain,
    first: closed ? 0 : (L - 1) * density,
    polygonPoints,
    values: 2 * Math.max(count, polygonPoints),
    scratch: scratchLength(n, mask, level, { dim: 2, closed }),
  };
}

/** Checks the control points of a curve and returns their number n: finite x, y pairs, at least minimumPoints. */
export function checkPoints(points: Points, mask: Mask, closed: boolean): number {
  const n = checkPointArray(points, 0);
  checkCount(n, mask, closed);
  return n;
}

function checkCount(n: number, mask: Mask, closed: boolean): void {
  const min = minimumPoints(mask, closed);
  if (!Number.isInteger(n) || n < min) {
    throw new RangeError(`points: ${closed ? 'a closed' : 'an open'} curve with this mask needs at least ${min} control points, got ${n}.`);
  }
}

/** How curvePoints draws: the curve's kind, and caller-owned memory to reuse. */
export interface CurvePointsOptions {
  readonly closed: boolean;
  /** Open curves only; 'free' when left out. */
  readonly ends?: Ends;
  /** Written into when it has the result's length, 2·count (it must not share memory with the points). */
  readonly out?: Float64Array | undefined;
  /** At least layout.scratch numbers, to subdivide in without allocating; its contents are overwritten. */
  readonly scratch?: Float64Array | undefined;
}

/**
 * The drawn points of a curve: exact points at the parameters domain[0] + i / M^level of its layout.
 * Closed and free curves are γ(t) = Σ P_k φ(t − k) (19): subdivide `level` times, then apply the limit
 * stencil. Interpolated ends subdivide Q = Cᵀ P instead, whose limit is Σ P_i b_i on the blending B-basis (§3),
 * from P_0 to P_(n−1). A RangeError names what is wrong, including a mask without a blending B-basis.
 */
export function curvePoints(points: Points, mask: Mask, level: number, options: CurvePointsOptions): Float64Array {
  checkMask(mask);
  const closed = closedOption(options);
  const { ends = 'free', out, scratch } = options;
  checkInteger(level, 'level', 0);
  if (ends !== 'free' && ends !== 'interpolate') throw new RangeError(`options.ends must be 'free' or 'interpolate', got ${String(ends)}.`);
  if (!closed && ends === 'interpolate') {
    const curve = openCurveEPI(points, mask, level);
    if (out === undefined) return curve;
    checkOut(out, curve.length, [points, scratch]);
    out.set(curve);
    return out;
  }
  const n = checkPoints(points, mask, closed);
  const layout = curveLayout(n, mask, level, closed, ends);
  checkOutputSize(layout.values, `curvePoints at level ${level}`);
  checkWork(layout.values * Math.ceil(mask.coefficients.length / mask.dilation) + 2 * layout.count * (layout.L + 1), `curvePoints at level ${level}`);
  const fine = subdivideToLevel(points, mask, level, { dim: 2, closed, scratch });
  if (out !== undefined) checkOut(out, 2 * layout.count, [points, scratch]);
  const phi = integerValues(mask);
  const curve = convolveRange(fine, phi, { dim: 2, closed, from: layout.first, to: layout.first + layout.count - 1, out });
  if (!closed) wholeAtTheEnds(curve, phi);
  return checkFiniteOutput(curve, 'curvePoints');
}

/**
 * The free range [L − 1, n] is where the shifts of φ add up to 1, ends included, as long as φ(0) = φ(L) = 0.
 * A φ with a jump there (the box: φ(0) = φ(L) = 1/2, the jumps' midpoints) would take half of a point that is
 * not there at each end: those two points are divided by their basis sums 1 − φ(L) and 1 − φ(0), which gives
 * the one-sided limits P_0 and P_(n−1) for the box.
 */
function wholeAtTheEnds(curve: Float64Array, phi: Float64Array): void {
  const L = phi.length - 1;
  const first = 1 - phi[L]!;
  const last = 1 - phi[0]!;
  if (first !== 1 && first > 0) for (let d = 0; d < 2; d++) curve[d]! /= first;
  if (last !== 1 && last > 0) for (let d = 0; d < 2; d++) curve[curve.length - 2 + d]! /= last;
}

/** Throws unless `out` has `length` numbers and shares no memory with the inputs. */
export function checkOut(out: Float64Array, length: number, inputs: readonly (Float64Array | undefined)[]): void {
  if (out.length !== length) throw new RangeError(`out must have length ${length} (the output's), got ${out.length}.`);
  if (inputs.some((input) => input?.buffer === out.buffer)) throw new RangeError('out must not share memory with the inputs.');
}

/**
 * The polygon that plain subdivision refines for this curve: the points themselves, or for interpolated
 * open ends Q = Cᵀ P with C the blending B-basis matrix on [0, n − L + 1] (§3). Σ P_i b_i(x) =
 * Σ_k Q_k φ(x − k + L − 1), and t = x + L − 1 ∈ [L − 1, n] is the range the free curve covers.
 */
export function controlPolygon(points: Points, mask: Mask, options: Pick<CurvePointsOptions, 'closed' | 'ends'>): Points {
  if (options.closed || (options.ends ?? 'free') === 'free') return points;
  return epiControlPolygon(points, mask);
}

/** Exact limit-curve points γ(i / M^level) of (19): curvePoints with free ends (`options` left out: an open polygon). */
export function limitPoints(points: Points, mask: Mask, level: number, options?: CurveOptions): Float64Array {
  return curvePoints(points, mask, level, { closed: closedOption(options) });
}
