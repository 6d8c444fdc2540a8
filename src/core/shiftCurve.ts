import type { Samples } from './types';

/** Where a curve of limit points comes from, as limitPoints(points, mask, level, { closed }) computed it. */
export interface CurveLayout {
  /** The level J: the curve samples γ at the parameters i / M^J. */
  readonly level: number;
  /** The dilation M. */
  readonly M: number;
  /** The support length L of φ. */
  readonly L: number;
  /** The number of control points. */
  readonly n: number;
  readonly closed: boolean;
}

/**
 * The limit curve after control point `index` moves by (dx, dy), from the curve before: by linearity of
 * γ(t) = Σ P_k φ(t − k) (19) it is γ + Δ·φ(t − index), read from the φ samples at level phiLevel ≥ J.
 * Returns a new array, or null when the samples cannot give it (phiLevel < J, or sizes that do not fit).
 */
export function shiftCurve(
  curve: Float64Array,
  phi: Samples,
  phiLevel: number,
  layout: CurveLayout,
  index: number,
  dx: number,
  dy: number,
): Float64Array | null {
  const { level, M, L, n, closed } = layout;
  if (![phiLevel, level, M, L, n, index].every(Number.isInteger)) return null;
  if (level < 0 || phiLevel < level || M < 2 || L < 1 || index < 0 || index >= n) return null;
  if (!Number.isFinite(dx) || !Number.isFinite(dy)) return null;
  const grow = M ** level;
  const stride = M ** (phiLevel - level);
  const span = L * grow;
  if (phi.y.length !== span * stride + 1) return null;
  // A closed curve starts at t = 0 and wraps with period n; an open one starts at t = L − 1 (limitPoints).
  const count = closed ? n * grow : (n - L + 1) * grow + 1;
  if (count < 1 || curve.length !== 2 * count) return null;
  const shifted = curve.slice();
  const first = closed ? index * grow : (index - L + 1) * grow;
  for (let u = 0; u <= span; u++) {
    let i = first + u;
    if (closed) i %= count;
    else if (i < 0) continue;
    else if (i >= count) break;
    const weight = phi.y[u * stride]!;
    shifted[2 * i] = shifted[2 * i]! + dx * weight;
    shifted[2 * i + 1] = shifted[2 * i + 1]! + dy * weight;
  }
  return shifted;
}
