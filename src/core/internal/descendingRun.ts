/** One in-place pass of the limit stencil over s with the weights w (the first nonzero tap at lo), for top ≥ j ≥ bottom. */
export interface DescendingRun {
  readonly s: Float64Array;
  readonly w: Float64Array;
  readonly lo: number;
  readonly top: number;
  readonly bottom: number;
}

/** The same pass writing, for the same j, the grid x_j = j / grid (grid = M^level) alongside. */
export interface GriddedRun extends DescendingRun {
  readonly x: Float64Array;
  readonly grid: number;
}

/**
 * s_j ← Σ_t w_t s_(j−lo−t) and x_j ← j / grid for j from top down to bottom (an even count), summed from t = 0 up,
 * two values a turn.
 */
export type DescendingRule = (run: GriddedRun) => void;
