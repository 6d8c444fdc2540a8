import { curveLayout, type Ends } from '../../core/index';
import type { FrameResult } from '../../worker/protocol';
import type { Design } from '../types';

/** The drawn limit curve with the parameter of each point: what the audio trace, the marker and the tables read. */
export interface CurveSamples {
  /** x, y interleaved, as the frame holds them. */
  readonly points: Float64Array;
  readonly closed: boolean;
  /** The parameter of point i is domain[0] + i / density. */
  readonly domain: readonly [number, number];
  readonly density: number;
  readonly count: number;
}

/** The frame's curve with its parameters, or null when there is no curve (too few points, no frame, a bad layout). */
export function curveSamples(design: Design, frame: FrameResult | null): CurveSamples | null {
  if (frame === null || frame.curve.length < 4) return null;
  const ends: Ends = frame.endsFallback !== undefined ? 'free' : design.ends;
  try {
    const layout = curveLayout(design.points.length, { coefficients: frame.mask, dilation: frame.dilation }, frame.level, design.closed, ends);
    const count = frame.curve.length / 2;
    return { points: frame.curve, closed: design.closed, domain: layout.domain, density: layout.density, count };
  } catch {
    return null;
  }
}

/** The parameter t of sample i. */
export const parameterAt = (samples: CurveSamples, i: number): number => samples.domain[0] + i / samples.density;
