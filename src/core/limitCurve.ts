import { checkPoints, curveLayout } from './curveLayout';
import { checkedIntegerValues } from './integerValues';
import { convolveRange } from './internal/convolve';
import { checkFiniteOutput, checkInteger, checkOut, closedOption } from './internal/limits';
import { checkOutputSize, checkWork } from './budgetChecks';
import { subdivideToLevel } from './internal/step';
import { checkMask } from './support';
import type { CheckedMask, CurveOptions, Mask, Points } from './types';

/*
 * Curves with free ends (and closed ones): γ(t) = Σ P_k φ(t − k). Kept apart from the curve through the end
 * points (openCurveEPI) so that a program that draws only these does not bundle the blending B-basis.
 */

/** Where a free curve is drawn: its kind, and caller-owned memory to reuse (curvePoints' options). */
export interface FreeCurveOptions {
  readonly closed: boolean;
  readonly out?: Float64Array | undefined;
  readonly scratch?: Float64Array | undefined;
}

/** curvePoints of a closed or free-ended curve: subdivide `level` times, then apply the limit stencil. */
export function freeCurvePoints(points: Points, mask: CheckedMask, level: number, options: FreeCurveOptions): Float64Array {
  const { closed, out, scratch } = options;
  const n = checkPoints(points, mask, closed);
  const layout = curveLayout(n, mask, level, closed);
  checkOutputSize(layout.values, `curvePoints at level ${level}`);
  checkWork(layout.values * Math.ceil(mask.coefficients.length / mask.dilation) + 2 * layout.count * (layout.L + 1), `curvePoints at level ${level}`);
  const fine = subdivideToLevel(points, mask, level, { dim: 2, closed, scratch });
  if (out !== undefined) checkOut(out, 2 * layout.count, [points, scratch]);
  const phi = checkedIntegerValues(mask);
  const curve = convolveRange(fine, phi, { dim: 2, closed, from: layout.first, to: layout.first + layout.count - 1, out });
  if (!closed) wholeAtTheEnds(curve, phi);
  return checkFiniteOutput(curve, 'curvePoints');
}

/**
 * The free range [L − 1, n] is where the shifts of φ add up to 1, ends included, as long as φ(0) = φ(L) = 0.
 * A φ with a jump there (the box: φ(0) = φ(L) = 1/2, the jumps' midpoints) would take half of a point that is
 * not there at each end: those two points are divided by their basis sums 1 − φ(L) and 1 − φ(0), which gives
 * the one-sided limits P_0 and P_(n−1) for the box.
 */
function wholeAtTheEnds(curve: Float64Array, phi: Float64Array): void {
  const L = phi.length - 1;
  const first = 1 - phi[L]!;
  const last = 1 - phi[0]!;
  if (first !== 1 && first > 0) for (let d = 0; d < 2; d++) curve[d]! /= first;
  if (last !== 1 && last > 0) for (let d = 0; d < 2; d++) curve[curve.length - 2 + d]! /= last;
}

/** Exact limit-curve points γ(i / M^level) of (19): curvePoints with free ends (`options` left out: an open polygon). */
export function limitPoints(points: Points, given: Mask, level: number, options?: CurveOptions): Float64Array {
  const mask = checkMask(given);
  checkInteger(level, 'level', 0);
  return freeCurvePoints(points, mask, level, { closed: closedOption(options) });
}
