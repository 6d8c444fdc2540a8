/**
 * A mask split into its M phases. Output Mq + r of a step of (20) is Σ_t a_(r+Mt) P_(q−t): phase r
 * holds a_r, a_(r+M), …, stored from r·width; phases past the first may have one tap fewer.
 */
export interface Phases {
  readonly weights: Float64Array;
  readonly counts: Int32Array;
  /** The most taps a phase has: output Mq + r reads the vectors q, q − 1, …, q − width + 1. */
  readonly width: number;
}

/** The phases of the mask a with dilation M; unused slots of short phases hold 0. */
export function phasesOf(a: Float64Array, M: number): Phases {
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

/** The blocks q ∈ [from, to) of one step, read from `data` and written to `out`. */
export interface InteriorRun {
  readonly data: Float64Array;
  readonly phases: Phases;
  readonly from: number;
  readonly to: number;
  readonly out: Float64Array;
}

/**
 * Writes outputs Mq … Mq + M − 1 of one step for q ∈ [from, to), where all vectors q − width + 1 … q
 * exist (from ≥ width − 1, to ≤ n), two blocks at a time (to − from even and positive). Every sum runs
 * from t = 0 up, starting at +0, as in (20).
 */
export type InteriorStep = (run: InteriorRun) => void;
