import { freeCurve } from './freeCurve';
import type { CheckedMask, Points } from './types';

/**
 * The clamped B-spline curve Σ P_i N_(i,m)(x) on [0, β], β = n − m, with knots 0 and β repeated m + 1 times and
 * the integers between, at x = i/M^level: the blending B-basis of φ = B_m, exactly (docs/math.md, "Checks").
 * Where no clamped knot reaches (spans m − 1 … β − m) it is the uniform curve, so those spans come from
 * limitPoints; the others from de Boor's algorithm, whose convex combinations lose no digits, for any m.
 */
export function clampedBSplineCurve(points: Points, mask: CheckedMask, m: number, level: number): Float64Array {
  const n = points.length / 2;
  const beta = n - m;
  const grow = mask.dilation ** level;
  const out = freeCurve(points, mask, level);
  const knots = clampedKnots(m, 0, beta);
  const spline: ClampedSpline = { points, knots, m, scratch: new Float64Array(2 * (m + 1)) };
  for (let j = 0; j < beta; j++) {
    if (j >= m - 1 && j <= beta - m) continue;
    for (let g = 0; g <= grow; g++) {
      if (g === grow && j + 1 < beta) continue;
      const i = j * grow + g;
      deBoor(spline, j, (j * grow + g) / grow);
      out[2 * i] = spline.scratch[2 * m]!;
      out[2 * i + 1] = spline.scratch[2 * m + 1]!;
    }
  }
  return out;
}

/** Knots on [α, β] for degree m: α and β each repeated m + 1 times, the integers between once. */
function clampedKnots(m: number, alpha: number, beta: number): Float64Array {
  return Float64Array.from({ length: beta - alpha + 2 * m + 1 }, (_, k) => Math.min(beta, Math.max(alpha, alpha + k - m)));
}

/**
 * The clamped B-spline basis N_(0,m) … N_(n−1,m) on [α, β] (n = β − α + m) at the points x of [α, β], by the
 * Cox–de Boor recursion (The NURBS Book, A2.2), whose terms are all ≥ 0: each value is exact to a few ulps
 * for any m. Each span is closed on the left, the last one on both sides.
 */
export function clampedBasisValues(m: number, alpha: number, beta: number, x: Float64Array): Float64Array[] {
  const knots = clampedKnots(m, alpha, beta);
  const basis = Array.from({ length: beta - alpha + m }, () => new Float64Array(x.length));
  const N = new Float64Array(m + 1);
  const left = new Float64Array(m + 1);
  const right = new Float64Array(m + 1);
  x.forEach((xg, g) => {
    const mu = m + Math.min(Math.floor(xg - alpha), beta - alpha - 1);
    N[0] = 1;
    for (let j = 1; j <= m; j++) {
      left[j] = xg - knots[mu + 1 - j]!;
      right[j] = knots[mu + j]! - xg;
      let saved = 0;
      for (let r = 0; r < j; r++) {
        const temp = N[r]! / (right[r + 1]! + left[j - r]!);
        N[r] = saved + right[r + 1]! * temp;
        saved = left[j - r]! * temp;
      }
      N[j] = saved;
    }
    for (let r = 0; r <= m; r++) basis[mu - m + r]![g] = N[r]!;
  });
  return basis;
}

/** A clamped B-spline curve of degree m, with the 2(m + 1) numbers of scratch space that de Boor's algorithm works in. */
interface ClampedSpline {
  readonly points: Points;
  readonly knots: Float64Array;
  readonly m: number;
  readonly scratch: Float64Array;
}

/**
 * de Boor's algorithm on span [j, j+1] (knot index μ = m + j) at x: the point lands in scratch[2m], scratch[2m + 1].
 * scratch[2r…] holds d_(μ−m+r), initially P_(j+r).
 */
function deBoor({ points, knots, m, scratch }: ClampedSpline, j: number, x: number): void {
  const mu = m + j;
  for (let r = 0; r <= m; r++) {
    scratch[2 * r] = points[2 * (j + r)]!;
    scratch[2 * r + 1] = points[2 * (j + r) + 1]!;
  }
  for (let level = 1; level <= m; level++) {
    for (let r = m; r >= level; r--) {
      const i = mu - m + r;
      const left = knots[i]!;
      const alpha = (x - left) / (knots[i + m + 1 - level]! - left);
      scratch[2 * r] = (1 - alpha) * scratch[2 * r - 2]! + alpha * scratch[2 * r]!;
      scratch[2 * r + 1] = (1 - alpha) * scratch[2 * r - 1]! + alpha * scratch[2 * r + 1]!;
    }
  }
}
