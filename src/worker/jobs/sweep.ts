import { bBasisBlocks, limitPoints, makeMask, openCurveEPI, refinableValues, supportLength, transposeApply } from '../../core/index';
import type { Mask, MaskSource } from '../../core/types';
import { checkLevel, curveValueCount, largestLevel, phiValueCount, polygonValueCount } from '../levelCap';
import { subdividedCurve } from '../subdividedCurve';

/** Most schemes one sweep may hold: each is a full curve, φ and mask. */
export const MAX_SWEEP_SCHEMES = 8;

export interface SweepInput {
  readonly schemes: readonly MaskSource[];
  readonly points: Float64Array;
  readonly closed: boolean;
  /** Open curves only: 'interpolate' draws the end-point-interpolating curve, as the frame worker does. */
  readonly ends?: 'free' | 'interpolate';
  readonly level: number;
  readonly phiLevel: number;
  /** Also return the level-1 … polygons control polygons (20), for the iteration view. */
  readonly polygons?: number;
}

export interface SweepItem {
  readonly scheme: MaskSource;
  readonly mask: Float64Array;
  readonly curve: Float64Array;
  readonly phi: { readonly x: Float64Array; readonly y: Float64Array };
  /** Level-1 … level-k control polygons, interleaved. */
  readonly levels: readonly Float64Array[];
  /** The curve level actually used: lower than asked when the 2^22-value cap was hit. */
  readonly level: number;
}

function curveAndLevels(input: SweepInput, mask: Mask, level: number, count: number): { curve: Float64Array; levels: Float64Array[] } {
  if (!input.closed && input.ends === 'interpolate') {
    if (count === 0) return { curve: openCurveEPI(input.points, mask, level), levels: [] };
    // Σ P_i b_i is plain subdivision of Q = Cᵀ P (docs/math.md, "Open curve with end-point interpolation").
    const beta = input.points.length / 2 - supportLength(mask) + 1;
    return subdividedCurve(transposeApply(bBasisBlocks(mask, 0, beta), input.points, 2), mask, level, count, false);
  }
  return subdividedCurve(input.points, mask, level, count, input.closed);
}

/** Curve, φ, mask and level polygons for each of several schemes on the same polygon: the overlays of the papers' figures. */
export function sweep(input: SweepInput): readonly SweepItem[] {
  if (input.schemes.length > MAX_SWEEP_SCHEMES) {
    throw new RangeError(`schemes must hold at most ${MAX_SWEEP_SCHEMES} schemes, got ${input.schemes.length}.`);
  }
  checkLevel(input.phiLevel, 'phiLevel');
  const polygons = input.polygons ?? 0;
  checkLevel(polygons, 'polygons');
  const n = input.points.length / 2;
  return input.schemes.map((scheme) => {
    const mask = makeMask(scheme);
    // The core's own check of the points first, so that a refusal names them before any work is done.
    limitPoints(input.points, mask, 0, { closed: input.closed });
    const level = largestLevel(input.level, 'level', (j) => curveValueCount(n, mask, j, input.closed));
    const count = largestLevel(Math.min(polygons, level), 'polygons', (k) => polygonValueCount(n, mask, k, input.closed));
    const phiLevel = largestLevel(input.phiLevel, 'phiLevel', (j) => phiValueCount(mask, j));
    const { curve, levels } = curveAndLevels(input, mask, level, count);
    return { scheme, mask: Float64Array.from(mask.coefficients), curve, phi: refinableValues(mask, phiLevel), levels, level };
  });
}
