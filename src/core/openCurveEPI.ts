import { bBasisBlocks, transposeApply } from './bbasis';
import { blendingCurve } from './blendingCurve';
import { clampedBSplineCurve } from './clampedBSpline';
import { checkInteger } from './limits';
import { checkPoints } from './limitPoints';
import { bsplineMask } from './masks/bspline';
import { boxFactorization, nonzeroRange } from './polynomial';
import { MAX_ROOT_DEGREE, polynomialRoots } from './roots';
import { checkMask, isSymmetric, supportLength } from './support';
import { totalPositivity } from './totalPositivity';
import type { Mask, Points } from './types';

/** The mask an open curve through its end points is built on: zero end coefficients dropped, φ a B-spline or not. */
interface EndBasis {
  readonly mask: Mask;
  /** The degree m when φ is the B-spline B_m (up to a shift), else null. */
  readonly degree: number | null;
}

/**
 * Exact points at x = i/M^level of the open curve Σ P_i b_i over [0, β], β = n − L + 1, with b the blending
 * B-basis (§3) of the shifts of φ: from P_0 to P_(n−1). Zero end coefficients (h = 0) only shift φ, so they are
 * dropped first. Where φ is a B-spline this is the clamped B-spline curve, computed by de Boor's algorithm at the
 * ends; otherwise the blending B-basis from exact φ samples near the ends (blendingCurve), which needs a totally
 * positive φ (a paper's theorem) and is refused without one. The box has no such curve.
 */
export function openCurveEPI(points: Points, mask: Mask, level: number): Float64Array {
  checkMask(mask);
  checkInteger(level, 'level', 0);
  const basis = endBasis(mask);
  const n = checkPoints(points, basis.mask, false);
  if (basis.degree !== null) return clampedBSplineCurve(points, basis.mask, basis.degree, level);
  const beta = n - supportLength(basis.mask) + 1;
  return blendingCurve(points, basis.mask, bBasisBlocks(basis.mask, 0, beta, { totallyPositive: true }), level);
}

/**
 * The control polygon Q = Cᵀ P whose plain subdivision with `mask` converges to the curve through the end points
 * (§3), and that mask (zero end coefficients dropped): the level-k polygons of openCurveEPI.
 */
export function epiControlPolygon(points: Points, mask: Mask): { readonly points: Float64Array; readonly mask: Mask } {
  checkMask(mask);
  const basis = endBasis(mask);
  const n = checkPoints(points, basis.mask, false);
  const beta = n - supportLength(basis.mask) + 1;
  const blocks = bBasisBlocks(basis.mask, 0, beta, { totallyPositive: true });
  return { points: transposeApply(blocks, points, 2), mask: basis.mask };
}

/** Throws unless the curve through the end points exists for this mask; returns the mask it is built on. */
function endBasis(mask: Mask): EndBasis {
  const { low, high } = nonzeroRange(mask.coefficients);
  const M = mask.dilation;
  const trimmed: Mask = low === 0 && high === mask.coefficients.length - 1 ? mask : {
    coefficients: mask.coefficients.slice(low, high + 1),
    dilation: M,
    ...(mask.source ? { source: mask.source } : {}),
  };
  const degree = bsplineDegree(trimmed);
  if (degree === 0) {
    throw new RangeError('mask: φ is the box, whose curve is piecewise constant and cannot run through both end points; use free ends.');
  }
  if (degree !== null) return { mask: trimmed, degree };
  if ((trimmed.coefficients.length - 1) % (M - 1) !== 0) {
    throw new RangeError('mask: its support is not a whole number of steps, so the blending B-basis of §3 does not apply; use free ends.');
  }
  const { proven, reason } = totalPositivityOf(trimmed);
  if (!proven) throw new RangeError(`mask: the blending B-basis needs a totally positive φ, and ${reason} Use free ends.`);
  return { mask: trimmed, degree: null };
}

/** m when the mask is M^−m (1 + z + … + z^(M−1))^(m+1), the B-spline B_m, to rounding; else null. */
function bsplineDegree(mask: Mask): number | null {
  const a = mask.coefficients;
  const M = mask.dilation;
  const m = (a.length - 1) / (M - 1) - 1;
  if (!Number.isInteger(m) || m < 0 || m > 200) return null;
  const b = bsplineMask(m, M).coefficients;
  const scale = Math.max(...b);
  return b.every((v, k) => Math.abs(v - a[k]!) <= 1e-13 * scale) ? m : null;
}

function totalPositivityOf(mask: Mask): { proven: boolean; reason: string } {
  if (mask.source) return totalPositivity(mask, isSymmetric(mask), []);
  const { remainder } = boxFactorization(mask.coefficients, mask.dilation);
  if (remainder.length - 1 > MAX_ROOT_DEGREE) return { proven: false, reason: 'its symbol is too long to test.' };
  return totalPositivity(mask, isSymmetric(mask), polynomialRoots(remainder));
}
