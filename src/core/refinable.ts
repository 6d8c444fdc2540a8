import { integerValues } from './integerValues';
import { checkInteger, checkOutputSize } from './limits';
import { convolveRange, lengthAfter, subdivideTimes } from './subdivide';
import { supportLength } from './support';
import type { Mask, Samples } from './types';

/** The M-adic grid x_i = offset + i / M^level for i = 0 … count−1. */
export function madicGrid(count: number, M: number, level: number, offset = 0): Float64Array {
  const grid = M ** level;
  // Dividing by the exact power M^level rounds once; multiplying by a rounded M^−level would round twice.
  const x = new Float64Array(count);
  for (let i = 0; i < count; i++) x[i] = offset + i / grid;
  return x;
}

/**
 * Applies the limit stencil: value_i = Σ_t s_(i−t) φ(t), for i = from … to, on a level-J sequence s
 * of `dim`-vectors (MATH.md, "Exact values"). Closed sequences wrap; open ones are zero outside.
 */
export function applyLimitStencil(
  sequence: Float64Array,
  dim: number,
  phi: Float64Array,
  closed: boolean,
  from: number,
  to: number,
): Float64Array {
  return convolveRange(sequence, dim, phi, closed, from, to);
}

/** φ(i / M^level) on [0, L], exact to rounding: the eigenvector at the integers, then refinement (18). */
export function refinableValues(mask: Mask, level: number): Samples {
  checkInteger(level, 'level', 0);
  const L = supportLength(mask);
  const M = mask.dilation;
  const count = L * M ** level + 1;
  checkOutputSize(2 * count, `refinableValues at level ${level}`);
  const phi = integerValues(mask);
  const impulse = subdivideTimes(new Float64Array([1]), 1, mask, level, false);
  return { x: madicGrid(count, M, level), y: applyLimitStencil(impulse, 1, phi, false, 0, count - 1) };
}

/**
 * The plain cascade iterate at `level`: the unit impulse subdivided `level` times, placed at i / M^level.
 * It converges to φ as the level grows, but is not exact at any level.
 */
export function cascadeIterate(mask: Mask, level: number): Samples {
  checkInteger(level, 'level', 0);
  const count = lengthAfter(1, mask, level, false);
  checkOutputSize(2 * count, `cascadeIterate at level ${level}`);
  supportLength(mask);
  const y = subdivideTimes(new Float64Array([1]), 1, mask, level, false);
  return { x: madicGrid(y.length, mask.dilation, level), y };
}
