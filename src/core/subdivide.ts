import { checkOutputSize } from './limits';
import type { CurveOptions, Mask, Points } from './types';

/** Length of one subdivision step's output for n input vectors. */
export function subdividedLength(n: number, mask: Mask, closed: boolean): number {
  const M = mask.dilation;
  return closed ? M * n : M * (n - 1) + mask.coefficients.length;
}

/**
 * One step of the subdivision algorithm (20), P'_j = Σ_k a_(j−Mk) P_k, on n vectors of `dim` numbers.
 * Closed sequences wrap (n → M·n); open ones grow to M(n−1)+K+1. `out` may be passed in to reuse memory.
 */
export function subdivideSequence(
  data: Float64Array,
  dim: number,
  mask: Mask,
  closed: boolean,
  out?: Float64Array,
): Float64Array {
  const a = mask.coefficients;
  const M = mask.dilation;
  const K = a.length - 1;
  const n = data.length / dim;
  const length = subdividedLength(n, mask, closed);
  const result = out && out.length === length * dim ? out : new Float64Array(length * dim);
  result.fill(0);
  // Polyphase form: output j = Mq + r gathers the taps a_(r+Mt) from the vectors q − t.
  for (let j = 0; j < length; j++) {
    const r = j % M;
    const q = (j - r) / M;
    const o = j * dim;
    for (let tap = r, t = 0; tap <= K; tap += M, t++) {
      let k = q - t;
      if (closed) {
        k %= n;
        if (k < 0) k += n;
      } else if (k < 0) {
        break;
      } else if (k >= n) {
        continue;
      }
      const w = a[tap]!;
      const s = k * dim;
      for (let d = 0; d < dim; d++) result[o + d]! += w * data[s + d]!;
    }
  }
  return result;
}

/** One step of the algorithm (20) on planar points [x0, y0, x1, y1, …]. */
export function subdivide(points: Points, mask: Mask, options: CurveOptions): Float64Array {
  const n = points.length / 2;
  if (!Number.isInteger(n) || n < 1) {
    throw new RangeError(`points must hold x, y pairs (an even, non-zero length), got length ${points.length}.`);
  }
  checkOutputSize(subdividedLength(n, mask, options.closed) * 2, 'subdivide');
  return subdivideSequence(points, 2, mask, options.closed);
}

/** The sequence after `level` steps of (20). */
export function subdivideTimes(data: Float64Array, dim: number, mask: Mask, level: number, closed: boolean): Float64Array {
  let current = data;
  for (let j = 0; j < level; j++) current = subdivideSequence(current, dim, mask, closed);
  return current === data ? Float64Array.from(data) : current;
}

/** Length after `level` steps, as a float so that it cannot overflow before the cap is checked. */
export function lengthAfter(n: number, mask: Mask, level: number, closed: boolean): number {
  const M = mask.dilation;
  const K = mask.coefficients.length - 1;
  const grow = M ** level;
  // Open: n_J = M^J (n − 1) + K (M^J − 1)/(M − 1) + 1.
  return closed ? grow * n : grow * (n - 1) + (K * (grow - 1)) / (M - 1) + 1;
}
