import { nonzeroRange } from './internal/polynomial';
import type { CheckedMask, Mask } from './types';

/**
 * The mask without its zero end coefficients: the same φ, shifted, and the one the curve through the end points is
 * built on. Dropping zeros keeps what checkMask checked (the dilation, finite coefficients), so a checked mask stays one.
 */
export function interpolationMask(mask: CheckedMask): CheckedMask;
export function interpolationMask(mask: Mask): Mask;
export function interpolationMask(mask: Mask): Mask {
  const { low, high } = nonzeroRange(mask.coefficients);
  if (low <= 0 && high === mask.coefficients.length - 1) return mask;
  if (low < 0) return mask;
  return { coefficients: mask.coefficients.slice(low, high + 1), dilation: mask.dilation, ...(mask.known ? { known: mask.known } : {}) };
}
