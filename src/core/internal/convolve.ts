import { PLANAR_RULES, SCALAR_RULES, planarTaps, scalarTaps } from './phaseRules';

/** Which outputs of a filter to compute, on what kind of sequence, and where to write them. */
export interface RangeOptions {
  readonly dim: number;
  readonly closed: boolean;
  /** The first and last output index i. */
  readonly from: number;
  readonly to: number;
  /** Written into when it has length (to − from + 1)·dim. */
  readonly out?: Float64Array | undefined;
}

/**
 * The filter value_i = Σ_t w_t s_(i−t) for i = from … to, on a sequence s of `dim`-vectors, summed from
 * t = 0 up: closed sequences wrap, open ones are zero outside. It is one phase of (20) with M = 1.
 */
export function convolveRange(sequence: Float64Array, weights: Float64Array, options: RangeOptions): Float64Array {
  const { dim, closed, from, to, out } = options;
  // Zero end taps (φ(0) = φ(L) = 0 for most masks) only shift the filter; a zero tap inside is kept,
  // which adds an exact zero for finite values.
  let lo = 0;
  let hi = weights.length - 1;
  while (lo <= hi && weights[lo] === 0) lo++;
  while (hi >= lo && weights[hi] === 0) hi--;
  const size = (to - from + 1) * dim;
  const result = out && out.length === size ? out : new Float64Array(size);
  if (lo > hi) return result.fill(0);
  filterRange(sequence, weights.subarray(lo, hi + 1), { dim, closed, from: from - lo, to: to - lo, out: result });
  return result;
}

function filterRange(sequence: Float64Array, w: Float64Array, { dim, closed, from, to, out }: RangeOptions & { readonly out: Float64Array }): void {
  const n = sequence.length / dim;
  const taps = w.length;
  const start = Math.min(to + 1, Math.max(from, taps - 1));
  const end = Math.max(start, Math.min(to + 1, n));
  if (dim === 2) {
    (PLANAR_RULES[taps] ?? planarTaps)({ data: sequence, weights: w, base: 0, taps, from: 2 * start, end: 2 * end, at: 2 * (start - from), step: 2, out });
  } else {
    const rule = SCALAR_RULES[taps] ?? scalarTaps;
    for (let d = 0; d < dim; d++) {
      rule({ data: sequence, weights: w, base: 0, taps, from: dim * start + d, end: dim * end, stride: dim, at: dim * (start - from) + d, step: dim, out });
    }
  }
  for (let i = from; i <= to; i++) {
    if (i >= start && i < end) i = end;
    if (i > to) break;
    const o = (i - from) * dim;
    for (let d = 0; d < dim; d++) {
      let sum = 0;
      for (let t = 0; t < taps; t++) {
        let k = i - t;
        if (closed) k = ((k % n) + n) % n;
        else if (k < 0 || k >= n) continue;
        sum += w[t]! * sequence[k * dim + d]!;
      }
      out[o + d] = sum;
    }
  }
}
