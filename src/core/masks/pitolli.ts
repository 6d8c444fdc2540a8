import { checkFinite, checkInteger } from '../internal/limits';
import type { Mask } from '../types';
import { bsplineMask } from './bspline';
import { message, verdictOf } from '../message';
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
  if (h >= 0 && h <= 1) return verdictOf(true, message('reason.tp.pitolliFirst', { h }));
  if (M === 2 && h > 0 && h < 2) return verdictOf(true, message('reason.tp.pitolliGpp', { h }));
  if (M === 2) return verdictOf(false, message('reason.tp.pitolliOutside2', { h }));
  return verdictOf(false, message('reason.tp.pitolliOutside', { h, M }));
}
