import { cascadeIterate, makeMask, refinableValues } from '../../core/index';
import type { MaskSource, Samples } from '../../core/types';

export interface CascadeInput {
  readonly scheme: MaskSource;
  /** Iterates at levels 1 … levels. */
  readonly levels: number;
}

export interface CascadeOutput {
  readonly iterates: readonly Samples[];
  /** The exact φ at the finest level. */
  readonly exact: Samples;
  /** Largest |iterate − φ| at each level, on that level's grid. */
  readonly errors: Float64Array;
}

/** The plain cascade iterates of a scheme's mask beside the exact φ, with the error at each level. */
export function cascade(input: CascadeInput): CascadeOutput {
  const mask = makeMask(input.scheme);
  const iterates: Samples[] = [];
  const errors = new Float64Array(input.levels);
  for (let level = 1; level <= input.levels; level++) {
    const iterate = cascadeIterate(mask, level);
    const exact = refinableValues(mask, level);
    let worst = 0;
    for (let i = 0; i < exact.y.length; i++) worst = Math.max(worst, Math.abs((iterate.y[i] ?? 0) - exact.y[i]!));
    errors[level - 1] = worst;
    iterates.push(iterate);
  }
  return { iterates, exact: refinableValues(mask, input.levels), errors };
}
