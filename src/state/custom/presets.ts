import { customOf, customScheme, FOUR_POINT_SIXTEENTH, makeMask, type CustomScheme } from '../../schemes/index';
import type { Scheme } from '../types';

/** A mask to start a custom one from: its id (the Presets menu names it by change.preset.<id>) and the scheme. */
export interface CustomPreset {
  readonly id: 'four-point' | 'ternary-four-point' | 'daubechies-d4';
  readonly scheme: CustomScheme;
}

const SQRT3 = Math.sqrt(3);

/**
 * The presets of the custom mask editor (issue 12): two interpolatory schemes, whose φ is not positive, and a
 * wavelet filter scaled from Σ a_k = √2 to the sum rule Σ a_k = 2 (Daubechies' D4 times √2).
 */
export const CUSTOM_PRESETS: readonly CustomPreset[] = [
  {
    id: 'four-point',
    scheme: customScheme(2, FOUR_POINT_SIXTEENTH),
  },
  {
    // P_(3i+1) = (−5 P_(i−1) + 60 P_i + 30 P_(i+1) − 4 P_(i+2))/81: the cubic through four points at 1/3.
    id: 'ternary-four-point',
    scheme: customScheme(3, [-4, -5, 0, 30, 60, 81, 60, 30, 0, -5, -4].map((v) => v / 81)),
  },
  {
    id: 'daubechies-d4',
    scheme: customScheme(2, [1 + SQRT3, 3 + SQRT3, 3 - SQRT3, 1 - SQRT3].map((v) => v / 4)),
  },
];

/** The custom scheme with the same mask as `scheme`: the current family's mask as a starting point. */
export function customFrom(scheme: Scheme): CustomScheme {
  return customOf(scheme, () => makeMask(scheme));
}
