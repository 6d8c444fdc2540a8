import { familyOf } from '../../schemes/index';
import type { Scheme } from '../../state/types';

/**
 * The same mask under the other family's name: GPP (m, h) is Pitolli N = m, M = 2, h_P = 2^(m−h),
 * and the Hurwitz range h > m − 1 is 0 < h_P < 2. Null when the scheme has no such twin.
 */
export function equivalentSchemeText(scheme: Scheme): string | null {
  return familyOf(scheme).twins(scheme).find((twin) => twin.text !== undefined)?.text ?? null;
}
