import { MAX_SWEEP_SCHEMES } from '../../core/budgets';
import { type Scheme } from '../../schemes/index';
import type { Ends } from '../../core/index';
import { computeCurveFrame, type CurveFrame } from '../curveFrame';
import { checkLevel } from '../requestGuard';
import { schemeSamples } from '../schemeCache';


export interface SweepInput {
  readonly schemes: readonly Scheme[];
  readonly points: Float64Array;
  readonly closed: boolean;
  /** Open curves only: 'interpolate' draws the end-point-interpolating curve, as the frame worker does. */
  readonly ends?: Ends;
  readonly level: number;
  readonly phiLevel: number;
  /** Also return the level-1 … polygons control polygons (20), for the iteration view. */
  readonly polygons?: number;
}

/** Curve, φ, mask and level polygons for each of several schemes on the same polygon: the overlays of the papers' figures. */
export function sweep(input: SweepInput): readonly CurveFrame[] {
  if (input.schemes.length > MAX_SWEEP_SCHEMES) {
    throw new RangeError(`schemes must hold at most ${MAX_SWEEP_SCHEMES} schemes, got ${input.schemes.length}.`);
  }
  checkLevel(input.phiLevel, 'phiLevel');
  const request = { points: input.points, closed: input.closed, ends: input.ends ?? 'free', level: input.level, levels: input.polygons ?? 0 };
  checkLevel(request.levels, 'polygons');
  return input.schemes.map((scheme) => computeCurveFrame(request, schemeSamples(scheme, input.phiLevel)));
}
