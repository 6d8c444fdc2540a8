import { isSymmetric } from './maskShape';
import { boxFactorization } from './polynomial';
import { MAX_ROOT_DEGREE, polynomialRoots } from './roots';
import type { CheckedMask, Complex, MaskInfo } from './types';
import { message, verdictOf } from './message';

type Verdict = MaskInfo['totalPositivity'];

/** Whether a paper proves φ totally positive: the verdict the mask's constructor knows, else from the symbol. */
export function totalPositivity(mask: CheckedMask, symmetric: boolean, roots: readonly Complex[]): Verdict {
  return mask.known?.totalPositivity ?? symbolVerdict(mask, symmetric, roots);
}

/** Without a known verdict: the second paper's §1 theorem, M = 2 with a Hurwitz symbol and a symmetric, positive mask. */
function symbolVerdict(mask: CheckedMask, symmetric: boolean, roots: readonly Complex[]): Verdict {
  // A symbol c·z^j (1 + z + … + z^(M−1))^r with nothing left over is a shifted B-spline's, for any M.
  if (roots.every((z) => z.re === 0 && z.im === 0) && mask.coefficients.some((v) => v !== 0)) {
    return verdictOf(true, message('reason.tp.boxPower'));
  }
  const positive = mask.coefficients.every((v) => v > 0);
  // Conservative: a root within rounding of the imaginary axis does not count as Hurwitz.
  const hurwitz = roots.every((z) => z.re < -1e-9 * Math.max(1, Math.hypot(z.re, z.im)));
  if (mask.dilation === 2 && hurwitz && symmetric && positive) {
    return verdictOf(true, message('reason.tp.hurwitz'));
  }
  return verdictOf(false, message('reason.tp.none'));
}

/** The verdict for a mask alone: the theorem its constructor knows, or for a mask without one the symbol test (roots computed here). */
export function totalPositivityOf(mask: CheckedMask): Verdict {
  if (mask.known?.totalPositivity) return mask.known.totalPositivity;
  const { remainder } = boxFactorization(mask.coefficients, mask.dilation);
  if (remainder.length - 1 > MAX_ROOT_DEGREE) return verdictOf(false, message('reason.tp.tooLong'));
  return totalPositivity(mask, isSymmetric(mask), polynomialRoots(remainder));
}
