import { limitPoints, makeMask, refinableValues } from '../../core/index';
import type { MaskSource } from '../../core/types';

export interface SweepInput {
  readonly schemes: readonly MaskSource[];
  readonly points: Float64Array;
  readonly closed: boolean;
  readonly level: number;
  readonly phiLevel: number;
}

export interface SweepItem {
  readonly scheme: MaskSource;
  readonly mask: Float64Array;
  readonly curve: Float64Array;
  readonly phi: { readonly x: Float64Array; readonly y: Float64Array };
}

/** Curve, φ and mask for each of several schemes on the same polygon: the overlays of the papers' figures. */
export function sweep(input: SweepInput): readonly SweepItem[] {
  return input.schemes.map((scheme) => {
    const mask = makeMask(scheme);
    return {
      scheme,
      mask: Float64Array.from(mask.coefficients),
      curve: limitPoints(input.points, mask, input.level, { closed: input.closed }),
      phi: refinableValues(mask, input.phiLevel),
    };
  });
}
