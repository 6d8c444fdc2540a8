import { checkPoints } from '../curve';
import type { Ends } from '../curve';
import { checkBoolean, checkPointArray } from '../internal/limits';
import { bsplineDegree } from '../masks/bspline';
import { interpolationMask } from '../openCurveEPI';
import { checkMask } from '../support';
import type { CheckedMask, Mask, Points } from '../types';

/** A curve written as a B-spline: Σ Q_k N_(k,degree)(t) over `domain`, on the knot vector `knots`. */
export interface BSplineForm {
  readonly degree: number;
  /** degree + (number of control points) + 1 knots, non-decreasing. */
  readonly knots: Float64Array;
  /** Interleaved [x0, y0, …]; a closed curve repeats its first `degree` points at the end. */
  readonly controlPoints: Float64Array;
  /** The parameter range the curve covers: knots[degree] … knots[knots.length − degree − 1]. */
  readonly domain: readonly [number, number];
}

export interface BSplineOptions {
  readonly closed: boolean;
  readonly ends?: Ends;
}

/**
 * The curve as a B-spline when φ is one: a mask whose numbers are bsplineMask(N, M)'s (N ≥ 1, any M) gives
 * φ = B_N on the integer knots, so γ(t) = Σ P_k φ(t − k) is the uniform B-spline of degree N (closed: its control
 * points wrapped, t ∈ [0, n]; free ends: t ∈ [N, n]) and the curve through the end points is the clamped one on
 * [0, n − N] (openCurveEPI). null for any other mask and for the box (N = 0), whose curve is not continuous.
 */
export function curveToBSpline(points: Points, mask: Mask, options: BSplineOptions): BSplineForm | null {
  return bsplineFormOf(points, checkMask(mask), options);
}

/** curveToBSpline for a mask already checked: curveToBezier checks once and comes in here. */
export function bsplineFormOf(points: Points, mask: CheckedMask, options: BSplineOptions): BSplineForm | null {
  checkBoolean(options.closed, 'options.closed');
  const { closed } = options;
  const ends = closed ? 'free' : options.ends ?? 'free';
  if (ends !== 'free' && ends !== 'interpolate') throw new RangeError(`options.ends must be 'free' or 'interpolate', got ${String(ends)}.`);
  const m = bsplineDegree(ends === 'interpolate' ? interpolationMask(mask) : mask);
  if (m === null || m === 0) return null;
  const n = ends === 'interpolate' ? checkPointArray(points, 0) : checkPoints(points, mask, closed);
  if (n < m + 1) throw new RangeError(`points: an open curve with this mask needs at least ${m + 1} control points, got ${n}.`);
  if (closed) {
    // Q_k = P_((k − m) mod n) on the knots −m, …, n + m: the period [0, n] holds n whole spans.
    const controlPoints = new Float64Array(2 * (n + m));
    for (let k = 0; k < n + m; k++) {
      const from = (((k - m) % n) + n) % n;
      controlPoints[2 * k] = points[2 * from]!;
      controlPoints[2 * k + 1] = points[2 * from + 1]!;
    }
    return { degree: m, knots: Float64Array.from({ length: n + 2 * m + 1 }, (_, k) => k - m), controlPoints, domain: [0, n] };
  }
  if (ends === 'free') {
    return { degree: m, knots: Float64Array.from({ length: n + m + 1 }, (_, k) => k), controlPoints: Float64Array.from(points), domain: [m, n] };
  }
  const beta = n - m;
  const knots = Float64Array.from({ length: n + m + 1 }, (_, k) => Math.min(beta, Math.max(0, k - m)));
  return { degree: m, knots, controlPoints: Float64Array.from(points), domain: [0, beta] };
}

/**
 * The blossom of the spline's span starting at knot index μ at the arguments u_1 … u_degree (de Boor's algorithm
 * with one argument per level): with a^(degree−i) b^i, the span's Bézier control point i.
 */
function blossom(spline: BSplineForm, mu: number, args: readonly number[], work: Float64Array, out: Float64Array, at: number): void {
  const { degree: m, knots, controlPoints } = spline;
  for (let r = 0; r <= m; r++) {
    work[2 * r] = controlPoints[2 * (mu - m + r)]!;
    work[2 * r + 1] = controlPoints[2 * (mu - m + r) + 1]!;
  }
  for (let level = 1; level <= m; level++) {
    const x = args[level - 1]!;
    for (let r = m; r >= level; r--) {
      const i = mu - m + r;
      const alpha = (x - knots[i]!) / (knots[i + m + 1 - level]! - knots[i]!);
      work[2 * r] = (1 - alpha) * work[2 * r - 2]! + alpha * work[2 * r]!;
      work[2 * r + 1] = (1 - alpha) * work[2 * r - 1]! + alpha * work[2 * r + 1]!;
    }
  }
  out[at] = work[2 * m]!;
  out[at + 1] = work[2 * m + 1]!;
}

/** The spline of degree 1, 2 or 3 as cubic Béziers, one per non-empty knot span of its domain, degree-elevated below 3. */
export function splineToCubics(spline: BSplineForm): Float64Array {
  const { degree: m, knots } = spline;
  if (m < 1 || m > 3) throw new RangeError(`spline degree must be 1, 2 or 3 for cubic Béziers, got ${m}.`);
  const spans: number[] = [];
  for (let mu = m; mu < knots.length - m - 1; mu++) if (knots[mu + 1]! > knots[mu]!) spans.push(mu);
  const out = new Float64Array(8 * spans.length);
  const work = new Float64Array(2 * (m + 1));
  const own = new Float64Array(8);
  spans.forEach((mu, s) => {
    const a = knots[mu]!, b = knots[mu + 1]!;
    for (let i = 0; i <= m; i++) blossom(spline, mu, Array.from({ length: m }, (_, l) => (l < m - i ? a : b)), work, own, 2 * i);
    const at = 8 * s;
    for (let d = 0; d < 2; d++) {
      const p = [own[d]!, own[2 + d]!, own[4 + d]!, own[6 + d]!];
      const c = m === 3 ? p : m === 2 ? [p[0]!, (p[0]! + 2 * p[1]!) / 3, (2 * p[1]! + p[2]!) / 3, p[2]!] : [p[0]!, (2 * p[0]! + p[1]!) / 3, (p[0]! + 2 * p[1]!) / 3, p[1]!];
      for (let k = 0; k < 4; k++) out[at + 2 * k + d] = c[k]!;
    }
  });
  return out;
}
