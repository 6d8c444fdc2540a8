import type { Scheme } from '../../state/types';
import { formatNumber } from './number';
import { t } from '../../i18n/catalog';

/** Pitolli's h_P = 2^(m−h) for the GPP (m, h) mask (docs/math.md, "The two families are the same"). */
export function pitolliHOfGpp(m: number, h: number): number {
  return 2 ** (m - h);
}

/** GPP's h = N − log₂ h_P for the dyadic Pitolli mask with 0 < h_P < 2 (the inverse of pitolliHOfGpp). */
export function gppHOfPitolli(N: number, hP: number): number {
  return N - Math.log2(hP);
}

/**
 * The same mask under the other family's name: GPP (m, h) is Pitolli N = m, M = 2, h_P = 2^(m−h),
 * and the Hurwitz range h > m − 1 is 0 < h_P < 2. Null when the scheme has no such twin.
 */
export function equivalentSchemeText(scheme: Scheme): string | null {
  if (scheme.family === 'gpp' && scheme.l === undefined) {
    const hP = formatNumber(pitolliHOfGpp(scheme.m, scheme.h));
    return t('properties.twinPitolli', { h: hP, N: String(scheme.m) });
  }
  if (scheme.family === 'pitolli' && scheme.M === 2 && scheme.h > 0 && scheme.h < 2) {
    const h = formatNumber(gppHOfPitolli(scheme.N, scheme.h));
    return t('properties.twinGpp', { m: String(scheme.N), h });
  }
  return null;
}
