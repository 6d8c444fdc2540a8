/**
 * Exact points of a curve at uniform parameters, indexed from 0: an open curve's `count` points, or a closed
 * curve's one period of `count` points, whose indices wrap (point count is point 0 again).
 */
export interface SampledCurve {
  readonly xy: Float64Array;
  readonly count: number;
  readonly closed: boolean;
}

/** The index of sample i in xy's points: wrapped for a closed curve, clamped to the ends for an open one. */
export function sampleIndex(curve: SampledCurve, i: number): number {
  if (curve.closed) return ((i % curve.count) + curve.count) % curve.count;
  return Math.min(curve.count - 1, Math.max(0, i));
}

export const sx = (curve: SampledCurve, i: number): number => curve.xy[2 * sampleIndex(curve, i)]!;
export const sy = (curve: SampledCurve, i: number): number => curve.xy[2 * sampleIndex(curve, i) + 1]!;

/** Indices a piece may reach: one period closed, the whole curve open. */
export const lastIndex = (curve: SampledCurve): number => (curve.closed ? curve.count : curve.count - 1);

/**
 * The unit tangent leaving sample i in the direction of `step` (+1 forwards, −1 backwards), by the one-sided
 * second-order difference (−3p_i + 4p_(i±1) − p_(i±2)) / 2: it sees a corner's own side, and on a smooth curve
 * the two sides agree to O(spacing²), so joins are smooth to that order. First order where the curve ends.
 */
export function tangent(curve: SampledCurve, i: number, step: 1 | -1, out: Float64Array): void {
  const reach = (k: number): boolean => curve.closed || (i + step * k >= 0 && i + step * k <= curve.count - 1);
  let tx: number, ty: number;
  if (reach(2)) {
    tx = -3 * sx(curve, i) + 4 * sx(curve, i + step) - sx(curve, i + 2 * step);
    ty = -3 * sy(curve, i) + 4 * sy(curve, i + step) - sy(curve, i + 2 * step);
  } else {
    tx = sx(curve, i + step) - sx(curve, i);
    ty = sy(curve, i + step) - sy(curve, i);
  }
  const length = Math.hypot(tx, ty);
  out[0] = length > 0 ? tx / length : 0;
  out[1] = length > 0 ? ty / length : 0;
}

/** Samples from … to (wrapped where closed) copied out as one run of points, for the loops that read them often. */
export function arc(curve: SampledCurve, from: number, to: number, out?: Float64Array): Float64Array {
  const length = 2 * (to - from + 1);
  const run = out !== undefined && out.length >= length ? out : new Float64Array(length);
  const { xy, count } = curve;
  for (let i = from; i <= to; i++) {
    const k = curve.closed ? ((i % count) + count) % count : Math.min(count - 1, Math.max(0, i));
    run[2 * (i - from)] = xy[2 * k]!;
    run[2 * (i - from) + 1] = xy[2 * k + 1]!;
  }
  return run;
}
