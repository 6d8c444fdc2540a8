import { checkFiniteOutput, checkOutputSize, checkPointArray, checkWork, closedOption } from './limits';
import { checkMask } from './support';
import { PLANAR_RULES, SCALAR_RULES, planarTaps, scalarTaps } from './phaseRules';
import { phasesOf, type Phases } from './phases';
import { planarInteriorStep } from './planarSteps';
import { scalarInteriorStep } from './scalarSteps';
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
  return step(data, dim, mask, closed, out, false);
}

/**
 * subdivideSequence for data whose step the caller has proved finite (finite data and a bound on
 * the growth): it skips the check that lets the written-out steps pad short phases with zero taps.
 */
export function subdivideFiniteSequence(data: Float64Array, dim: number, mask: Mask, closed: boolean, out?: Float64Array): Float64Array {
  return step(data, dim, mask, closed, out, true);
}

function step(data: Float64Array, dim: number, mask: Mask, closed: boolean, out: Float64Array | undefined, finite: boolean): Float64Array {
  const M = mask.dilation;
  const n = data.length / dim;
  const length = subdividedLength(n, mask, closed);
  const result = out && out.length === length * dim ? out : new Float64Array(length * dim);
  const phases = phasesOf(mask.coefficients, M);
  // Output block q (outputs Mq … Mq+M−1) reads the vectors q − width + 1 … q; for q in [first, n) all exist.
  const first = phases.width - 1;
  // The written-out steps take blocks in pairs; an odd one left over goes with the edges.
  const unrolled = dim === 2 ? planarInteriorStep(M, phases.width) : dim === 1 ? scalarInteriorStep(M, phases.width) : undefined;
  if (unrolled && n - first >= 2 && (finite || allPhasesFull(phases) || allFinite(data))) {
    const end = first + 2 * Math.floor((n - first) / 2);
    unrolled(data, phases, first, end, result);
    if (end < n) edgeBlock(data, dim, phases, M, closed, end, length, result);
  } else if (dim === 2) planarInterior(data, phases, M, first, n, result);
  else componentInterior(data, dim, phases, M, first, n, result);
  const blocks = Math.ceil(length / M);
  for (let q = 0; q < Math.min(first, blocks); q++) edgeBlock(data, dim, phases, M, closed, q, length, result);
  for (let q = Math.max(first, n); q < blocks; q++) edgeBlock(data, dim, phases, M, closed, q, length, result);
  return result;
}

function allPhasesFull({ counts, width }: Phases): boolean {
  return counts.every((count) => count === width);
}

/** Whether every entry is finite: x − x is +0 for those and NaN for ±∞ and NaN. Four sums keep it quick. */
function allFinite(data: Float64Array): boolean {
  let s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  const end = data.length - (data.length % 4);
  for (let i = 0; i < end; i += 4) {
    s0 += data[i]! - data[i]!;
    s1 += data[i + 1]! - data[i + 1]!;
    s2 += data[i + 2]! - data[i + 2]!;
    s3 += data[i + 3]! - data[i + 3]!;
  }
  for (let i = end; i < data.length; i++) s0 += data[i]! - data[i]!;
  return s0 + s1 + s2 + s3 === 0;
}

// Blocks of outputs small enough to stay in cache while each phase makes its pass over them.
const BLOCK = 1024;

/** Blocks q ∈ [first, end) for planar points, phase by phase, each with a loop unrolled for its tap count. */
function planarInterior(data: Float64Array, phases: Phases, M: number, first: number, end: number, result: Float64Array): void {
  const { weights, counts, width } = phases;
  for (let q0 = first; q0 < end; q0 += BLOCK) {
    const q1 = Math.min(end, q0 + BLOCK);
    for (let r = 0; r < M; r++) {
      const rule = PLANAR_RULES[counts[r]!] ?? planarTaps;
      rule(data, weights, r * width, counts[r]!, 2 * q0, 2 * q1, 2 * (M * q0 + r), 2 * M, result);
    }
  }
}

/** Blocks q ∈ [first, end) for vectors of any other dimension: each component alone, with the same sums. */
function componentInterior(data: Float64Array, dim: number, phases: Phases, M: number, first: number, end: number, result: Float64Array): void {
  const { weights, counts, width } = phases;
  for (let r = 0; r < M; r++) {
    const rule = SCALAR_RULES[counts[r]!] ?? scalarTaps;
    for (let d = 0; d < dim; d++) rule(data, weights, r * width, counts[r]!, dim * first + d, dim * end, dim, dim * (M * first + r) + d, dim * M, result);
  }
}

/**
 * The filter value_i = Σ_t w_t s_(i−t) for i = from … to, on a sequence s of `dim`-vectors, summed from
 * t = 0 up: closed sequences wrap, open ones are zero outside. It is one phase of (20) with M = 1.
 * `out` (of length (to − from + 1)·dim) may be passed in to reuse memory.
 */
export function convolveRange(
  sequence: Float64Array,
  dim: number,
  weights: Float64Array,
  closed: boolean,
  from: number,
  to: number,
  out?: Float64Array,
): Float64Array {
  // Zero end taps (φ(0) = φ(L) = 0 for most masks) only shift the filter; a zero tap inside is kept,
  // which adds an exact zero for finite values.
  let lo = 0;
  let hi = weights.length - 1;
  while (lo <= hi && weights[lo] === 0) lo++;
  while (hi >= lo && weights[hi] === 0) hi--;
  const size = (to - from + 1) * dim;
  const result = out && out.length === size ? out : new Float64Array(size);
  if (lo > hi) return result.fill(0);
  filterRange(sequence, dim, weights.subarray(lo, hi + 1), closed, from - lo, to - lo, result);
  return result;
}

function filterRange(sequence: Float64Array, dim: number, w: Float64Array, closed: boolean, from: number, to: number, out: Float64Array): void {
  const n = sequence.length / dim;
  const taps = w.length;
  const start = Math.min(to + 1, Math.max(from, taps - 1));
  const end = Math.max(start, Math.min(to + 1, n));
  if (dim === 2) {
    (PLANAR_RULES[taps] ?? planarTaps)(sequence, w, 0, taps, 2 * start, 2 * end, 2 * (start - from), 2, out);
  } else {
    const rule = SCALAR_RULES[taps] ?? scalarTaps;
    for (let d = 0; d < dim; d++) rule(sequence, w, 0, taps, dim * start + d, dim * end, dim, dim * (start - from) + d, dim, out);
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

/** Block q where vectors wrap around (closed) or run off either end (open: taken as zero). */
function edgeBlock(data: Float64Array, dim: number, phases: Phases, M: number, closed: boolean, q: number, length: number, result: Float64Array): void {
  const { weights, counts, width } = phases;
  const n = data.length / dim;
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
/** Options of subdivide: whether the polygon is closed, and optionally where to write. */
export interface SubdivideOptions extends CurveOptions {
  /** A Float64Array of the right length to write into, for reuse (it must not share memory with the points). */
  readonly out?: Float64Array;
}

/**
 * One step of the algorithm (20) on planar points [x0, y0, x1, y1, …]; into `options.out` when given.
 * `options` left out: an open polygon.
 */
export function subdivide(points: Points, mask: Mask, options?: SubdivideOptions): Float64Array {
  checkMask(mask);
  const closed = closedOption(options);
  const n = checkPointArray(points, 1);
  const length = subdividedLength(n, mask, closed) * 2;
  checkOutputSize(length, 'subdivide');
  checkWork(length * Math.ceil(mask.coefficients.length / mask.dilation), 'subdivide');
  const out = options?.out;
  if (out !== undefined) {
    if (!(out instanceof Float64Array)) throw new RangeError('options.out must be a Float64Array.');
    if (out.length !== length) throw new RangeError(`options.out must have length ${length} (the output's), got ${out.length}.`);
    if (out.buffer === points.buffer) throw new RangeError('options.out must not share memory with points.');
  }
  // Finite points and a step that cannot overflow: max |P| times the largest phase sum of |a_k| stays finite.
  if (largestMagnitude(points) * phaseGrowth(mask) < 1e300) return subdivideFiniteSequence(points, 2, mask, closed, out);
  return checkFiniteOutput(subdivideSequence(points, 2, mask, closed, out), 'subdivide');
}

/** max_r Σ_t |a_(r+Mt)|: the most one step can multiply the size of finite data by. */
export function phaseGrowth(mask: Mask): number {
  const a = mask.coefficients;
  const M = mask.dilation;
  let growth = 0;
  for (let r = 0; r < M; r++) {
    let sum = 0;
    for (let k = r; k < a.length; k += M) sum += Math.abs(a[k]!);
    growth = Math.max(growth, sum);
  }
  return growth;
}

function largestMagnitude(values: Float64Array): number {
  let largest = 0;
  for (let i = 0; i < values.length; i++) largest = Math.max(largest, Math.abs(values[i]!));
  return largest;
}

/** The sequence after `level` steps of (20). */
export function subdivideTimes(data: Float64Array, dim: number, mask: Mask, level: number, closed: boolean): Float64Array {
  if (level === 0) return Float64Array.from(data);
  // Steps 1 … level−1 write into two scratch buffers in turn (odd steps into one, even into the other);
  // only the last step allocates, so that the result owns its buffer.
  const n = data.length / dim;
  const size = (j: number) => dim * lengthAfter(n, mask, j, closed);
  const last = level - 1;
  const odd = new Float64Array(last >= 1 ? size(last % 2 === 1 ? last : last - 1) : 0);
  const even = new Float64Array(last >= 2 ? size(last % 2 === 0 ? last : last - 1) : 0);
  let current = data;
  for (let j = 1; j <= last; j++) {
    current = subdivideSequence(current, dim, mask, closed, (j % 2 === 1 ? odd : even).subarray(0, size(j)));
  }
  return subdivideSequence(current, dim, mask, closed);
}

/** Length after `level` steps, as a float so that it cannot overflow before the cap is checked. */
export function lengthAfter(n: number, mask: Mask, level: number, closed: boolean): number {
  const M = mask.dilation;
  const K = mask.coefficients.length - 1;
  const grow = M ** level;
  // Open: n_J = M^J (n − 1) + K (M^J − 1)/(M − 1) + 1.
  return closed ? grow * n : grow * (n - 1) + (K * (grow - 1)) / (M - 1) + 1;
}
