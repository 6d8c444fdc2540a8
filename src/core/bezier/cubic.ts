/** Cubic Bézier pieces stored as 8 numbers from `at`: start, first control, second control, end. */

/** The point of the cubic at u, written into out[0], out[1]. */
export function cubicPoint(c: ArrayLike<number>, at: number, u: number, out: Float64Array): void {
  const v = 1 - u;
  const b0 = v * v * v, b1 = 3 * v * v * u, b2 = 3 * v * u * u, b3 = u * u * u;
  out[0] = b0 * c[at]! + b1 * c[at + 2]! + b2 * c[at + 4]! + b3 * c[at + 6]!;
  out[1] = b0 * c[at + 1]! + b1 * c[at + 3]! + b2 * c[at + 5]! + b3 * c[at + 7]!;
}

/** The point, first and second derivatives at u: out[0..5] = x, y, x', y', x'', y''. */
export function cubicJet(c: ArrayLike<number>, at: number, u: number, out: Float64Array): void {
  const v = 1 - u;
  for (let d = 0; d < 2; d++) {
    const p0 = c[at + d]!, p1 = c[at + 2 + d]!, p2 = c[at + 4 + d]!, p3 = c[at + 6 + d]!;
    out[d] = v * v * v * p0 + 3 * v * v * u * p1 + 3 * v * u * u * p2 + u * u * u * p3;
    out[2 + d] = 3 * (v * v * (p1 - p0) + 2 * v * u * (p2 - p1) + u * u * (p3 - p2));
    out[4 + d] = 6 * (v * (p2 - 2 * p1 + p0) + u * (p3 - 2 * p2 + p1));
  }
}

/**
 * One Newton step towards the parameter of the cubic's point nearest to (x, y), from u, kept in [0, 1]; the
 * step is skipped where the distance's second derivative is not positive (it would climb).
 */
export function newtonStep(c: ArrayLike<number>, at: number, x: number, y: number, u: number, jet: Float64Array): number {
  cubicJet(c, at, u, jet);
  const dx = jet[0]! - x, dy = jet[1]! - y;
  const first = dx * jet[2]! + dy * jet[3]!;
  const second = jet[2]! * jet[2]! + jet[3]! * jet[3]! + dx * jet[4]! + dy * jet[5]!;
  if (!(second > 0)) return u;
  return Math.min(1, Math.max(0, u - first / second));
}

/** Distance from (x, y) to the segment from (ax, ay) to (bx, by). */
export function segmentDistance(x: number, y: number, ax: number, ay: number, bx: number, by: number): number {
  const ex = bx - ax, ey = by - ay;
  const length2 = ex * ex + ey * ey;
  const s = length2 > 0 ? Math.min(1, Math.max(0, ((x - ax) * ex + (y - ay) * ey) / length2)) : 0;
  return distance(ax + s * ex - x, ay + s * ey - y);
}

/** The length of (dx, dy): Math.hypot guards against overflow, slowly, in loops where design units never come near it. */
export const distance = (dx: number, dy: number): number => Math.sqrt(dx * dx + dy * dy);
