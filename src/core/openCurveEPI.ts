import { checkedBBasisBlocks, transposeApply } from './bbasis';
import { refinableSamples } from './refinable';
import { blendingCurve } from './internal/blendingCurve';
import { clampedBSplineCurve } from './internal/clampedBSpline';
import { checkInteger, checkPointArray } from './internal/limits';
import { checkOutputSize, checkWork } from './budgetChecks';
import { interpolationMask } from './interpolationMask';
import { totalPositivityOf } from './internal/totalPositivity';
import { bsplineDegree } from './masks/bspline';
import { checkMask, supportLength } from './support';
import type { CheckedMask, Mask, Points } from './types';

export { interpolationMask };

/**
 * Exact points at x = i/M^level of the open curve Σ P_i b_i over [0, β], β = n − L + 1, with b the blending
 * B-basis (§3) of the shifts of φ: from P_0 to P_(n−1). Zero end coefficients (h = 0) only shift φ, so they are
 * dropped first (interpolationMask), and L is theirs. Where φ is a B-spline this is the clamped B-spline curve,
 * computed by de Boor's algorithm at the ends; otherwise the blending B-basis from exact φ samples near the ends
 * (blendingCurve), which needs a totally positive φ (a paper's theorem) and is refused without one. The box has
 * no such curve.
 */
export function openCurveEPI(points: Points, given: Mask, level: number): Float64Array {
  const mask = checkMask(given);
  checkInteger(level, 'level', 0);
  const basis = endBasis(mask);
  const n = checkEndPoints(points, basis.mask);
  const L = supportLength(basis.mask);
  const grow = basis.mask.dilation ** level;
  const count = (n - L + 1) * grow + 1;
  const fine = n * grow + ((basis.mask.coefficients.length - 1) * grow) / (basis.mask.dilation - 1);
  checkOutputSize(2 * Math.max(count, fine), `openCurveEPI at level ${level}`);
  // Subdivision, then at each end about L·M^level points at O(L²) each (the replayed elimination, or de Boor).
  const taps = Math.ceil(basis.mask.coefficients.length / basis.mask.dilation);
  checkWork(2 * (fine * taps + count * L) + 4 * L ** 3 * grow, `openCurveEPI at level ${level}`);
  if (basis.degree !== null) return clampedBSplineCurve(points, basis.mask, basis.degree, level);
  return blendingCurve(points, basis.mask, checkedBBasisBlocks(basis.mask, 0, n - L + 1, { totallyPositive: true }), level, refinableSamples(basis.mask, level).y);
}

/**
 * The control polygon Q = Cᵀ P whose plain subdivision with interpolationMask(mask) converges to the curve
 * through the end points (§3): the level-k polygons of openCurveEPI.
 */
export function epiControlPolygon(points: Points, given: Mask): Float64Array {
  const mask = checkMask(given);
  const basis = endBasis(mask);
  const n = checkEndPoints(points, basis.mask);
  const blocks = checkedBBasisBlocks(basis.mask, 0, n - supportLength(basis.mask) + 1, { totallyPositive: true });
  return transposeApply(blocks, points, 2);
}

/** The mask an open curve through its end points is built on, and the degree m when φ is the B-spline B_m. */
interface EndBasis {
  readonly mask: CheckedMask;
  readonly degree: number | null;
}

/** Throws unless the curve through the end points exists for this mask, naming the hypothesis that fails. */
function endBasis(mask: CheckedMask): EndBasis {
  const trimmed = interpolationMask(mask);
  const M = mask.dilation;
  const degree = bsplineDegree(trimmed);
  if (degree === 0) {
    throw new RangeError('mask: φ is the box, whose curve is piecewise constant and cannot run through both end points; use free ends.');
  }
  if (degree !== null) return { mask: trimmed, degree };
  if ((trimmed.coefficients.length - 1) % (M - 1) !== 0) {
    throw new RangeError('mask: its support is not a whole number of steps, so the blending B-basis of §3 does not apply; use free ends.');
  }
  const { proven, reason } = totalPositivityOf(trimmed);
  if (!proven) throw new RangeError(`mask: the blending B-basis needs a totally positive φ, and ${lowerFirst(reason)} Use free ends.`);
  return { mask: trimmed, degree: null };
}

function checkEndPoints(points: Points, mask: CheckedMask): number {
  const n = checkPointArray(points, 0);
  const min = Math.max(2, supportLength(mask));
  if (n < min) throw new RangeError(`points: an open curve with this mask needs at least ${min} control points, got ${n}.`);
  return n;
}

const lowerFirst = (text: string): string => text.charAt(0).toLowerCase() + text.slice(1);
