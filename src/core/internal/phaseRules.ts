// One phase of a step of (20) at a time, for any dilation: each rule is a loop over the output vectors
// of that phase (stepping by M), a fixed dot product for its tap count. subdivisionStep falls back on
// these where no written-out step fits, and convolveRange uses them with M = 1.
export { PLANAR_RULES, SCALAR_RULES } from './generated/unrolledRules';

/**
 * One pass of one phase: out[o] = Σ_t w_(base+t) · input_(s−t) for the inputs s from `from` to `end`, o
 * from `at` stepping by `step`. The sums run from t = 0 up, starting at +0, exactly as in (20).
 */
export interface PhaseRun {
  readonly data: Float64Array;
  readonly weights: Float64Array;
  /** Where the phase's taps start in `weights`. */
  readonly base: number;
  readonly taps: number;
  /** The first and (exclusive) last input index, in numbers. */
  readonly from: number;
  readonly end: number;
  /** The first output index, in numbers, and the step between outputs. */
  readonly at: number;
  readonly step: number;
  readonly out: Float64Array;
}

/** The run on planar points (inputs step by 2: x, y). */
export type PlanarRule = (run: PhaseRun) => void;

/** The run on one component of vectors `stride` numbers apart. */
export type ScalarRule = (run: PhaseRun & { readonly stride: number }) => void;

/** The planar rule for any tap count, with an inner loop over the taps. */
export function planarTaps({ data, weights, base, taps, from, end, at, step, out }: PhaseRun): void {
  for (let s = from, o = at; s < end; s += 2, o += step) {
    let x = 0;
    let y = 0;
    for (let t = 0, k = s; t < taps; t++, k -= 2) {
      x += weights[base + t]! * data[k]!;
      y += weights[base + t]! * data[k + 1]!;
    }
    out[o] = x;
    out[o + 1] = y;
  }
}

/** The one-component rule for any tap count, with an inner loop over the taps. */
export function scalarTaps({ data, weights, base, taps, from, end, stride, at, step, out }: PhaseRun & { readonly stride: number }): void {
  for (let s = from, o = at; s < end; s += stride, o += step) {
    let sum = 0;
    for (let t = 0, k = s; t < taps; t++, k -= stride) sum += weights[base + t]! * data[k]!;
    out[o] = sum;
  }
}
