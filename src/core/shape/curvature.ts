import type { Points } from '../types';
import { checkPlanar, extent, SHAPE_TOLERANCE } from './planar';

/**
 * Signed curvature κ = (x′y″ − y′x″)/|γ′|³ of a curve sampled at uniformly spaced parameters (the exact
 * limit points γ(i/M^level)), from central differences; the spacing cancels, so it is not needed.
 * Open ends use one-sided differences. κ > 0 turns left. NaN where the curve stands still (γ′ ≈ 0).
 */
export function curvature(points: Points, closed: boolean): Float64Array {
  const n = checkPlanar(points, 'points');
  const out = new Float64Array(n).fill(Number.NaN);
  if (n < 3) return out;
  const still = SHAPE_TOLERANCE * extent(points);
  const x = (i: number) => points[2 * i]!;
  const y = (i: number) => points[2 * i + 1]!;
  for (let i = 0; i < n; i++) {
    let dx: number, dy: number, ddx: number, ddy: number;
    if (closed || (i > 0 && i < n - 1)) {
      const a = (i - 1 + n) % n, c = (i + 1) % n;
      dx = (x(c) - x(a)) / 2;
      dy = (y(c) - y(a)) / 2;
      ddx = x(c) - 2 * x(i) + x(a);
      ddy = y(c) - 2 * y(i) + y(a);
    } else {
      // The second-order one-sided first derivative, forwards at the start and backwards at the end.
      const s = i === 0 ? 1 : -1;
      const b = i + s, c = i + 2 * s;
      dx = s * (-3 * x(i) + 4 * x(b) - x(c)) / 2;
      dy = s * (-3 * y(i) + 4 * y(b) - y(c)) / 2;
      ddx = x(i) - 2 * x(b) + x(c);
      ddy = y(i) - 2 * y(b) + y(c);
    }
    const speed = Math.hypot(dx, dy);
    if (speed > still) out[i] = (dx * ddy - dy * ddx) / speed ** 3;
  }
  return out;
}
