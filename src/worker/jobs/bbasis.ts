import { blendingBBasis, makeMask } from '../../core/index';
import type { MaskSource } from '../../core/types';

export interface BBasisInput {
  readonly scheme: MaskSource;
  readonly alpha: number;
  readonly beta: number;
  readonly level: number;
}

export interface BBasisOutput {
  readonly x: Float64Array;
  readonly basis: readonly Float64Array[];
}

/** The blending B-basis of a scheme's φ on [α, β]. */
export function bbasis(input: BBasisInput): BBasisOutput {
  const { x, basis } = blendingBBasis(makeMask(input.scheme), input.alpha, input.beta, input.level);
  return { x, basis };
}
