import type { CheckedMask } from './types';
import { PLANAR_RULES, SCALAR_RULES, planarTaps, scalarTaps } from './phaseRules';
import { phasesOf, type Phases } from './phases';
import { planarInteriorStep, scalarInteriorStep } from './generated/interiorSteps';

/** How one step reads and writes: vectors of `dim` numbers, a closed (wrapping) or open sequence. */
export interface StepOptions {
  readonly dim: number;
  readonly closed: boolean;
  /** Written into when it has the output's length (it must not share memory with the data). */
  readonly out?: Float64Array | undefined;
}

/** What every part of one step reads: the data, its phases and where the output goes. */
interface Step {
  readonly data: Float64Array;
  readonly dim: number;
  readonly closed: boolean;
  readonly phases: Phases;
  readonly M: number;
  /** Input vectors. */
  readonly n: number;
  /** Output vectors. */
  readonly length: number;
  readonly result: Float64Array;
}

/**
 * One step of the subdivision algorithm (20), P'_j = Σ_k a_(j−Mk) P_k, on n vectors of `dim` numbers.
 * Closed sequences wrap (n → M·n); open ones grow to M(n−1)+K+1.
 */
export function subdivisionStep(data: Float64Array, mask: CheckedMask, options: StepOptions): Float64Array {
  const { dim, closed, out } = options;
  const M = mask.dilation;
  const n = data.length / dim;
  const length = sequenceLength(n, mask, 1, closed);
  const result = out && out.length === length * dim ? out : new Float64Array(length * dim);
  const phases = phasesOf(mask.coefficients, M);
  const step: Step = { data, dim, closed, phases, M, n, length, result };
  // Output block q (outputs Mq … Mq+M−1) reads the vectors q − width + 1 … q; for q in [first, n) all exist.
  const first = phases.width - 1;
  // The written-out steps take blocks in pairs; an odd one left over goes with the edges.
  const taps = mask.coefficients.length;
  const unrolled = dim === 2 ? planarInteriorStep(M, taps) : dim === 1 ? scalarInteriorStep(M, taps) : undefined;
  if (unrolled && n - first >= 2) {
    const end = first + 2 * Math.floor((n - first) / 2);
    unrolled({ data, phases, from: first, to: end, out: result });
    if (end < n) edgeBlock(step, end);
  } else if (dim === 2) planarInterior(step, first, n);
  else componentInterior(step, first, n);
  const blocks = Math.ceil(length / M);
  for (let q = 0; q < Math.min(first, blocks); q++) edgeBlock(step, q);
  for (let q = Math.max(first, n); q < blocks; q++) edgeBlock(step, q);
  return result;
}

/** How a sequence is subdivided level after level; `scratch`, when large enough, holds every array. */
export interface LevelOptions {
  readonly dim: number;
  readonly closed: boolean;
  /**
   * Caller-owned memory of at least scratchLength(…) numbers: the result is then a view into it (valid until
   * the scratch is used again) and nothing is allocated. Without it, the result owns its buffer.
   */
  readonly scratch?: Float64Array | undefined;
}

/** The sequence after `level` steps of (20). */
export function subdivideToLevel(data: Float64Array, mask: CheckedMask, level: number, options: LevelOptions): Float64Array {
  const { dim, closed, scratch } = options;
  if (level === 0) return Float64Array.from(data);
  // Steps write into two halves in turn, so that the last one lands in the first half; without scratch
  // only steps 1 … level−1 use them, and the last step allocates, so that the result owns its buffer.
  const n = data.length / dim;
  const size = (j: number) => dim * sequenceLength(n, mask, j, closed);
  const own = scratch !== undefined && scratch.length >= scratchLength(n, mask, level, options);
  const last = own ? level : level - 1;
  const lastSize = last >= 1 ? size(last) : 0;
  const halves = own ? scratch : new Float64Array(lastSize + (last >= 2 ? size(last - 1) : 0));
  let current = data;
  for (let j = 1; j <= last; j++) {
    // Step `last` lands in the first half, last−1 in the second, and so on back, alternately.
    const from = (last - j) % 2 === 0 ? 0 : lastSize;
    current = subdivisionStep(current, mask, { dim, closed, out: halves.subarray(from, from + size(j)) });
  }
  return own ? current : subdivisionStep(current, mask, { dim, closed });
}

/** The scratch that subdivideToLevel(n vectors, mask, level) needs to allocate nothing: the last two levels. */
export function scratchLength(n: number, mask: CheckedMask, level: number, options: Pick<LevelOptions, 'dim' | 'closed'>): number {
  const { dim, closed } = options;
  if (level === 0) return 0;
  return dim * (sequenceLength(n, mask, level, closed) + (level >= 2 ? sequenceLength(n, mask, level - 1, closed) : 0));
}

/** Length after `level` steps, as a float so that it cannot overflow before the cap is checked. */
export function sequenceLength(n: number, mask: CheckedMask, level: number, closed: boolean): number {
  const M = mask.dilation;
  const K = mask.coefficients.length - 1;
  const grow = M ** level;
  // Open: n_J = M^J (n − 1) + K (M^J − 1)/(M − 1) + 1.
  return closed ? grow * n : grow * (n - 1) + (K * (grow - 1)) / (M - 1) + 1;
}

// Blocks of outputs small enough to stay in cache while each phase makes its pass over them.
const BLOCK = 1024;

/** Blocks q ∈ [first, end) for planar points, phase by phase, each with a loop unrolled for its tap count. */
function planarInterior({ data, phases, M, result }: Step, first: number, end: number): void {
  const { weights, counts, width } = phases;
  for (let q0 = first; q0 < end; q0 += BLOCK) {
    const q1 = Math.min(end, q0 + BLOCK);
    for (let phase = 0; phase < M; phase++) {
      const taps = counts[phase]!;
      const rule = PLANAR_RULES[taps] ?? planarTaps;
      rule({ data, weights, base: phase * width, taps, from: 2 * q0, end: 2 * q1, at: 2 * (M * q0 + phase), step: 2 * M, out: result });
    }
  }
}

/** Blocks q ∈ [first, end) for vectors of any other dimension: each component alone, with the same sums. */
function componentInterior({ data, dim, phases, M, result }: Step, first: number, end: number): void {
  const { weights, counts, width } = phases;
  for (let phase = 0; phase < M; phase++) {
    const taps = counts[phase]!;
    const rule = SCALAR_RULES[taps] ?? scalarTaps;
    for (let d = 0; d < dim; d++) {
      rule({ data, weights, base: phase * width, taps, from: dim * first + d, end: dim * end, stride: dim, at: dim * (M * first + phase) + d, step: dim * M, out: result });
    }
  }
}

/** Block q where vectors wrap around (closed) or run off either end (open: taken as zero). */
function edgeBlock({ data, dim, closed, phases, M, n, length, result }: Step, q: number): void {
  const { weights, counts, width } = phases;
  for (let phase = 0; phase < M && M * q + phase < length; phase++) {
    const o = (M * q + phase) * dim;
    for (let d = 0; d < dim; d++) {
      let sum = 0;
      for (let t = 0; t < counts[phase]!; t++) {
        let k = q - t;
        if (closed) k = ((k % n) + n) % n;
        else if (k < 0 || k >= n) continue;
        sum += weights[phase * width + t]! * data[k * dim + d]!;
      }
      result[o + d] = sum;
    }
  }
}
