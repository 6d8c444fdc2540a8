import { checkFinite, checkInteger } from '../internal/limits';
import type { Mask } from '../types';
import { bsplineMask } from './bspline';
import { signedText as fullNumber } from '../internal/signedText';
import type { TotalPositivity } from '../types';

/**
 * Pitolli's h-family (25): a_k = h·b_{k,N,M} + (1−h)·b_{k−1,M+N−4,M}, for M ∈ {2, 3}, N ≥ 2.
 * Any finite h is accepted; the first paper proves total positivity for 0 ≤ h ≤ 1.
 * Its symbol is M^−N box^(N+M−3) (h·box^(4−M) + M^(4−M) (1−h) z) up to a power: N + M − 3 factors, 4 − M more at h = 1.
 */
export function pitolliMask(h: number, N: number, M: number): Mask {
  checkFinite(h, 'h');
  if (M !== 2 && M !== 3) {
    const why = typeof M === 'number' && Number.isInteger(M) && M >= 4 ? ': for M ≥ 4 the formula does not fit inside the mask length' : '';
    throw new RangeError(`M must be 2 or 3 for the Pitolli family (25), got ${String(M)}${why}.`);
  }
  checkInteger(N, 'N', 2);
  const high = bsplineMask(N, M).coefficients;
  const low = bsplineMask(M + N - 4, M).coefficients;
  const coefficients = new Float64Array(high.length);
  for (let k = 0; k < high.length; k++) {
    coefficients[k] = h * high[k]! + (1 - h) * (low[k - 1] ?? 0);
  }
  return { coefficients, dilation: M, known: { factors: N + M - 3 + (h === 1 ? 4 - M : 0), totalPositivity: pitolliVerdict(h, M) } };
}

/** The first paper's theorem for 0 ≤ h ≤ 1, and for M = 2 the second paper's through GPP (m, h). */
export function pitolliVerdict(h: number, M: number): TotalPositivity {
  if (h >= 0 && h <= 1) {
    return { proven: true, reason: `0 ≤ h = ${fullNumber(h)} ≤ 1: the first paper proves φ totally positive (its refs. [10], [12]).` };
  }
  if (M === 2 && h > 0 && h < 2) {
    return {
      proven: true,
      reason: `h = ${fullNumber(h)} is in 0 < h < 2: this mask is GPP (m, h′) with m = N and h′ = N − log2 ${fullNumber(h)}, whose symbol is Hurwitz (second paper).`,
    };
  }
  if (M === 2) {
    return {
      proven: false,
      reason: `h = ${fullNumber(h)} is outside [0, 2), the range the papers prove for M = 2 ([0, 1] in the first, 0 < h < 2 through GPP (m, h)).`,
    };
  }
  return { proven: false, reason: `h = ${fullNumber(h)} is outside [0, 1], the range the first paper proves for M = ${M}.` };
}
