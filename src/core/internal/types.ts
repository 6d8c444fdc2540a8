// The floor of core: the types every core module shares. It imports only the floor's messages, and core/internal/ may read it.
import type { MessageRef } from './message';

/**
 * What a mask's constructor knows from its closed form, so that maskInfo need not estimate it: the number of
 * factors (1 + z + … + z^(M−1)) of its symbol, and a paper's verdict on total positivity for these parameters.
 */
/** Whether a theorem proves φ totally positive, and which (or why none applies): in English, and as a message. */
export interface TotalPositivity {
  readonly proven: boolean;
  readonly reason: string;
  /** Absent in a verdict a package user wrote by hand (Mask.known). */
  readonly message?: MessageRef;
}

export interface MaskFacts {
  readonly factors?: number;
  readonly totalPositivity?: TotalPositivity;
}

/** A refinement mask a_0 … a_K with dilation M: φ(x) = Σ a_k φ(Mx − k). */
export interface Mask {
  readonly coefficients: Float64Array;
  readonly dilation: number;
  readonly known?: MaskFacts;
}

/** Planar points interleaved as [x0, y0, x1, y1, …]. */
export type Points = Float64Array;

/** Samples y[i] = g(x[i]). */
export interface Samples {
  readonly x: Float64Array;
  readonly y: Float64Array;
}

export interface CurveOptions {
  readonly closed: boolean;
}

export interface Complex {
  readonly re: number;
  readonly im: number;
}

/** What φ is, from the difference schemes (regularity.ts): continuous, bounded with jumps, unbounded, or undecided. */
export type Continuity = 'continuous' | 'discontinuous' | 'unbounded' | 'unknown';

/** Convergence and smoothness of the subdivision scheme and its φ, and the test that showed them. */
export interface Regularity {
  /**
   * The scheme converges (uniformly, from any control points) to a continuous limit: true when shown
   * (the difference scheme is contractive), false when disproven (or the sum rule fails), null when the test is undecided.
   */
  readonly converges: boolean | null;
  /**
   * 'continuous' when converges; 'unbounded' when the cascade grows exponentially (a product of the difference
   * scheme's matrices has spectral radius > 1); 'discontinuous' when it does not converge but does not grow so.
   */
  readonly continuity: Continuity;
  /** The largest k with φ ∈ C^k shown (−1: φ is not shown continuous; see continuity). */
  readonly smoothness: number;
  /** Whether φ is shown not to be C^(smoothness+1) (so smoothness is the exact order), for the scheme. */
  readonly smoothnessExact: boolean;
  /** Bounds on the Hölder exponent of φ (k − log_M of the bounds on the k-th difference scheme's spectral radius), when continuous. */
  readonly holder: { readonly lower: number; readonly upper: number } | null;
  /** The test used and its numbers, in one or two sentences: "φ is C¹: … ‖S^4‖∞ = 0.62 < 1; not C²: …". */
  readonly test: string;
  /** The same, as clauses for the app's catalog (core/message.ts). */
  readonly testMessage?: readonly MessageRef[];
}

/** What maskInfo reports about a mask (see maskInfo.ts). */
export interface MaskInfo extends Regularity {
  /** Σ a_k; M for every mask that has a normalised refinable function. */
  readonly sum: number;
  /** Σ_k a_(Mk+r) for r = 0 … M−1: all 1 under the sum rule. */
  readonly phaseSums: readonly number[];
  /** Every phase sums to 1 (to 1e-9): the condition for Σ φ(x − k) = 1 and for convergence. */
  readonly sumRule: boolean;
  readonly symmetric: boolean;
  /** Every a_k > 0 (zero end coefficients, as at h = 0, make it false). */
  readonly positive: boolean;
  /**
   * The support [i0/(M−1), i1/(M−1)] of φ, from the first and last non-zero coefficients a_i0, a_i1
   * (h = 0, N = 2, M = 2 gives the box on [1, 2]).
   */
  readonly support: readonly [number, number];
  /** L = ⌈K/(M−1)⌉: φ is sampled on [0, L] (refinableValues), which holds the support. */
  readonly supportLength: number;
  /** The largest r with (1 + z + … + z^(M−1))^r dividing the symbol. */
  readonly factors: number;
  /** Polynomials up to this degree lie in the span of the shifts of φ (factors − 1). */
  readonly polynomialDegree: number;
  /** Degree that S f reproduces with ξ_k = k + L/2: 1 when factors ≥ 2 and the mask is symmetric, else 0. */
  readonly reproductionDegree: number;
  /**
   * S f is proven to preserve monotonicity and convexity: it reproduces linear functions (factors ≥ 2, symmetric)
   * and a paper proves φ totally positive. Outside that, whether S f keeps shape must be computed.
   */
  readonly shapePreserving: boolean;
  /** The remaining factor q(z), coefficients from z^0, and its roots. */
  readonly remainder: Float64Array;
  readonly roots: readonly Complex[];
  /** Whether a paper proves total positivity for these parameters, and the reason in words. */
  readonly totalPositivity: { readonly proven: boolean; readonly reason: string };
}

declare const checkedMask: unique symbol;
/**
 * A mask that checkMask (support.ts) has accepted: an integer dilation 2 ≤ M ≤ 64 and at least two finite
 * coefficients. Public functions check a Mask once; the functions they call inward take a CheckedMask, so that
 * none of them can be handed an unchecked one, and none checks again.
 */
export type CheckedMask = Mask & { readonly [checkedMask]: true };

/**
 * C in block-diagonal form: the square blocks hold the rows near the two ends (one block when the
 * interval is so short that they overlap); every other row of C is the identity row.
 */
export interface BBasisBlocks {
  readonly n: number;
  readonly blocks: readonly BBasisBlock[];
}

/**
 * Rows start … start + rows.length − 1 of C; also as the elimination (for a B-spline, knot insertion) made them,
 * so that it can be replayed on function values: f_target ← f_target − ratio·f_source in order from f = u, then
 * b_row = scales[row]·f_row (rows counted from start). On values each step's result stays bounded, whereas the entries of C grow like m!.
 */
export interface BBasisBlock {
  readonly start: number;
  readonly rows: Float64Array[];
  readonly steps: readonly { readonly target: number; readonly source: number; readonly ratio: number }[];
  readonly scales: Float64Array;
}
