import type { CurveLayout } from './curve';
import type { Samples } from './types';

/** One control point's move, and the φ samples that carry it to the curve. */
export interface PointShift {
  /** The moved control point. */
  readonly index: number;
  readonly dx: number;
  readonly dy: number;
  /** φ sampled at spacing M^−phiLevel on [0, L] (refinableValues(mask, phiLevel)). */
  readonly phi: Samples;
  readonly phiLevel: number;
}

/**
 * The limit curve after control point `index` moves by (dx, dy), from the curve before, laid out as
 * `layout` says: by linearity of γ(t) = Σ P_k φ(t − k) (19) it is γ + Δ·φ(t − index), read from the φ
 * samples at phiLevel ≥ level. Returns a new array, or null when the samples cannot give it (phiLevel <
 * level, sizes that do not fit, or interpolated ends, whose basis is not the shifts of φ).
 */
export function shiftCurve(curve: Float64Array, layout: CurveLayout, shift: PointShift): Float64Array | null {
  const { level, M, L, n, closed, ends, density, count, domain } = layout;
  const { index, dx, dy, phi, phiLevel } = shift;
  if (ends !== 'free' || !Number.isInteger(phiLevel) || !Number.isInteger(index)) return null;
  if (phiLevel < level || index < 0 || index >= n) return null;
  if (!Number.isFinite(dx) || !Number.isFinite(dy)) return null;
  const stride = M ** (phiLevel - level);
  const span = L * density;
  if (phi.y.length !== span * stride + 1 || curve.length !== 2 * count) return null;
  const shifted = curve.slice();
  // φ(t − index) lives on t ∈ [index, index + L]; point i of the curve lies at t = domain[0] + i / density.
  const first = (index - domain[0]) * density;
  // An open curve's two end points are divided by their basis sums 1 − φ(L) and 1 − φ(0) (curvePoints).
  const startSum = 1 - phi.y[phi.y.length - 1]!;
  const endSum = 1 - phi.y[0]!;
  for (let u = 0; u <= span; u++) {
    let i = first + u;
    if (closed) i %= count;
    else if (i < 0) continue;
    else if (i >= count) break;
    let weight = phi.y[u * stride]!;
    if (!closed && i === 0 && startSum !== 1 && startSum > 0) weight /= startSum;
    if (!closed && i === count - 1 && endSum !== 1 && endSum > 0) weight /= endSum;
    shifted[2 * i] = shifted[2 * i]! + dx * weight;
    shifted[2 * i + 1] = shifted[2 * i + 1]! + dy * weight;
  }
  return shifted;
}
