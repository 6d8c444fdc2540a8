import { checkBoolean, checkInteger, checkPointArray } from './internal/limits';
import { scratchLength, sequenceLength } from './internal/step';
import { interpolationMask } from './interpolationMask';
import { checkMask, supportLength } from './support';
import type { Mask, Points } from './types';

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
export function minimumPoints(given: Mask, closed: boolean): number {
  const mask = checkMask(given);
  checkBoolean(closed, 'closed');
  return closed ? 2 : Math.max(2, supportLength(mask));
}

/**
 * The layout of the curve of n control points at `level`: its point count, parameter range and the sizes
 * of the arrays behind it. Throws a RangeError naming the parameter when n, the level or the ends are invalid.
 */
export function curveLayout(n: number, given: Mask, level: number, closed: boolean, ends: Ends = 'free'): CurveLayout {
  const checked = checkMask(given);
  checkInteger(level, 'level', 0);
  checkBoolean(closed, 'closed');
  if (ends !== 'free' && ends !== 'interpolate') throw new RangeError(`ends must be 'free' or 'interpolate', got ${String(ends)}.`);
  // Interpolated ends are built on the mask without its zero end coefficients (openCurveEPI).
  const mask = !closed && ends === 'interpolate' ? interpolationMask(checked) : checked;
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
