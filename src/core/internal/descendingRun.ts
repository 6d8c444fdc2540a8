/** One in-place pass of the limit stencil over s with the weights w (the first nonzero tap at lo), for top ≥ j > bottom. */
export interface DescendingRun {
  readonly s: Float64Array;
  readonly w: Float64Array;
  readonly lo: number;
  readonly top: number;
  readonly bottom: number;
}

/** s_j ← Σ_t w_t s_(j−lo−t) for j from top down to bottom + 1 (an even count), summed from t = 0 up, two values a turn. */
export type DescendingRule = (run: DescendingRun) => void;
