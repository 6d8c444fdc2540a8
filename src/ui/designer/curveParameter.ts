import type { Ends } from '../../state/types';

/** How a frame's drawn points sit on the parameter line. */
export interface CurveLayout {
  readonly dilation: number;
  readonly level: number;
  /** The support length L of φ. */
  readonly support: number;
  readonly closed: boolean;
  readonly ends: Ends;
}

/**
 * The parameter of drawn point i: γ(t) = Σ P_k φ(t − k) is drawn at t = i / M^level, from 0 on a closed
 * curve, from L − 1 on an open one (where the basis sums to 1); with interpolated ends the blending B-basis
 * runs over [0, n − L + 1], from 0.
 */
export function curveParameter(index: number, layout: CurveLayout): number {
  const t = index / layout.dilation ** layout.level;
  return !layout.closed && layout.ends === 'free' ? t + layout.support - 1 : t;
}

/** The arguments x = t − k of φ that take part at t: every x in [0, L] that differs from t by a whole number. */
export function phiArguments(t: number, support: number): number[] {
  const fraction = t - Math.floor(t);
  const xs: number[] = [];
  for (let x = fraction; x <= support + 1e-9; x += 1) xs.push(Math.min(x, support));
  return xs;
}
