import { checkBoolean } from '../internal/limits';
import type { Points } from '../types';
import { checkPlanar } from './planar';

/** How a curvature comb is drawn: along a closed or an open curve, with teeth `scale`·|κ| long, none over `maxLength`. */
export interface CombOptions {
  readonly closed: boolean;
  readonly scale: number;
  readonly maxLength: number;
}

/**
 * The tips of a curvature comb: tooth i runs from γ_i along the normal, away from the centre of
 * curvature, with length `scale`·|κ_i| capped at `maxLength`. A point with undefined κ gets no tooth (tip = γ_i).
 */
export function combTeeth(points: Points, kappa: Float64Array, options: CombOptions): Float64Array {
  const n = checkPlanar(points, 'points');
  if (kappa.length !== n) throw new RangeError(`kappa must have one value per point (${n}), got ${kappa.length}.`);
  const { closed, scale, maxLength } = checkCombOptions(options);
  const tips = Float64Array.from(points);
  for (let i = 0; i < n; i++) {
    const k = kappa[i]!;
    const a = closed ? (i - 1 + n) % n : Math.max(0, i - 1);
    const c = closed ? (i + 1) % n : Math.min(n - 1, i + 1);
    const tx = points[2 * c]! - points[2 * a]!;
    const ty = points[2 * c + 1]! - points[2 * a + 1]!;
    const t = Math.hypot(tx, ty);
    if (!Number.isFinite(k) || t === 0) continue;
    const length = Math.sign(k) * Math.min(maxLength, scale * Math.abs(k));
    // The left normal is (−ty, tx)/t; a left turn (κ > 0) has its centre there, so the tooth points the other way.
    tips[2 * i] = points[2 * i]! + (length * ty) / t;
    tips[2 * i + 1] = points[2 * i + 1]! - (length * tx) / t;
  }
  return tips;
}

function checkCombOptions(options: CombOptions): CombOptions {
  if (typeof options !== 'object' || options === null) {
    throw new RangeError(`options must be an object { closed, scale, maxLength }, got ${String(options)}.`);
  }
  const { closed, scale, maxLength } = options;
  checkBoolean(closed, 'options.closed');
  if (!(scale >= 0) || !Number.isFinite(scale)) throw new RangeError(`options.scale must be a finite number ≥ 0, got ${String(scale)}.`);
  if (!(maxLength >= 0)) throw new RangeError(`options.maxLength must be a number ≥ 0 (Infinity for no cap), got ${String(maxLength)}.`);
  return options;
}

/**
 * A comb scale that makes the typical tooth (the 90th percentile of |κ|) a tenth of `size` long,
 * so that one spike at a corner does not shrink every other tooth to nothing. 0 for a straight curve.
 */
export function combScale(kappa: Float64Array, size: number): number {
  const magnitudes = Array.from(kappa, Math.abs).filter((k) => Number.isFinite(k) && k > 0).sort((a, b) => a - b);
  if (magnitudes.length === 0 || !(size > 0)) return 0;
  const typical = magnitudes[Math.min(magnitudes.length - 1, Math.floor(0.9 * magnitudes.length))]!;
  return (0.1 * size) / typical;
}
