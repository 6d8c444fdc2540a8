import { checkOutputSize } from './limits';
import type { CurveOptions, Mask, Points } from './types';

/** Length of one subdivision step's output for n input vectors. */
export function subdividedLength(n: number, mask: Mask, closed: boolean): number {
  const M = mask.dilation;
  return closed ? M * n : M * (n - 1) + mask.coefficients.length;
}

/** The mask split into its M phases: phase r holds a_r, a_(r+M), …, stored from r·width. */
interface Phases {
  readonly weights: Float64Array;
  readonly counts: Int32Array;
  /** The most taps any phase has: output Mq + r reads the vectors q, q − 1, …, q − width + 1. */
  readonly width: number;
}

function phasesOf(a: Float64Array, M: number): Phases {
  const width = Math.ceil(a.length / M);
  const weights = new Float64Array(M * width);
  const counts = new Int32Array(M);
  for (let tap = 0; tap < a.length; tap++) {
    const r = tap % M;
    weights[r * width + counts[r]!] = a[tap]!;
    counts[r]!++;
  }
  return { weights, counts, width };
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
  const M = mask.dilation;
  const n = data.length / dim;
  const length = subdividedLength(n, mask, closed);
  const result = out && out.length === length * dim ? out : new Float64Array(length * dim);
  const phases = phasesOf(mask.coefficients, M);
  // Output block q (outputs Mq … Mq+M−1) reads the vectors q − width + 1 … q; inside [first, last] all exist.
  const first = phases.width - 1;
  const last = n - 1;
  const blocks = Math.ceil(length / M);
  if (dim === 2) interior2(data, phases, M, first, last, result);
  else interior(data, dim, phases, M, first, last, result);
  for (let q = 0; q < blocks; q++) {
    if (q < first || q > last) edgeBlock(data, dim, phases, M, n, closed, q, length, result);
  }
  return result;
}

// The hot loop for planar points: no modulo, no bounds tests, two running sums.
function interior2(data: Float64Array, phases: Phases, M: number, first: number, last: number, result: Float64Array): void {
  const { weights, counts, width } = phases;
  for (let r = 0; r < M; r++) {
    const taps = counts[r]!;
    const base = r * width;
    for (let q = first, o = 2 * (M * first + r); q <= last; q++, o += 2 * M) {
      let x = 0;
      let y = 0;
      for (let t = 0, k = 2 * q; t < taps; t++, k -= 2) {
        const w = weights[base + t]!;
        x += w * data[k]!;
        y += w * data[k + 1]!;
      }
      result[o] = x;
      result[o + 1] = y;
    }
  }
}

function interior(data: Float64Array, dim: number, phases: Phases, M: number, first: number, last: number, result: Float64Array): void {
  const { weights, counts, width } = phases;
  for (let q = first; q <= last; q++) {
    for (let r = 0; r < M; r++) {
      const o = (M * q + r) * dim;
      const base = r * width;
      for (let d = 0; d < dim; d++) {
        let sum = 0;
        for (let t = 0; t < counts[r]!; t++) sum += weights[base + t]! * data[(q - t) * dim + d]!;
        result[o + d] = sum;
      }
    }
  }
}

// A block whose vectors wrap around (closed) or run off either end (open, taken as zero).
function edgeBlock(
  data: Float64Array,
  dim: number,
  phases: Phases,
  M: number,
  n: number,
  closed: boolean,
  q: number,
  length: number,
  result: Float64Array,
): void {
  const { weights, counts, width } = phases;
  for (let r = 0; r < M && M * q + r < length; r++) {
    const o = (M * q + r) * dim;
    for (let d = 0; d < dim; d++) {
      let sum = 0;
      for (let t = 0; t < counts[r]!; t++) {
        let k = q - t;
        if (closed) k = ((k % n) + n) % n;
        else if (k < 0 || k >= n) continue;
        sum += weights[r * width + t]! * data[k * dim + d]!;
      }
      result[o + d] = sum;
    }
  }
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
