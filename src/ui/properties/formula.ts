import { familyOf, type MaskFormula } from '../../schemes/index';
import type { Scheme } from '../../state/types';

export type { MaskFormula };

/** The mask formula of the scheme's family (B-spline (13), Pitolli (25), GPP (16) or (20), …), from its module. */
export function maskFormula(scheme: Scheme): MaskFormula {
  return familyOf(scheme).formula(scheme);
}
