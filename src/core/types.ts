/** Where a mask came from, so that maskInfo can name the paper's proven range. */
export type MaskSource =
  | { readonly family: 'bspline'; readonly N: number; readonly M: number }
  | { readonly family: 'pitolli'; readonly h: number; readonly N: number; readonly M: number }
  | { readonly family: 'gpp'; readonly m: number; readonly h: number; readonly l?: number };

/** A refinement mask a_0 … a_K with dilation M: φ(x) = Σ a_k φ(Mx − k). */
export interface Mask {
  readonly coefficients: Float64Array;
  readonly dilation: number;
  readonly source?: MaskSource;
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

/** What maskInfo reports about a mask (see maskInfo.ts). */
export interface MaskInfo {
  /** Σ a_k; M for every mask that has a normalised refinable function. */
  readonly sum: number;
  readonly symmetric: boolean;
  /** Every a_k > 0 (zero end coefficients, as at h = 0, make it false). */
  readonly positive: boolean;
  /** L = K/(M−1): φ is supported on [0, L]. */
  readonly support: number;
  /** The largest r with (1 + z + … + z^(M−1))^r dividing the symbol. */
  readonly factors: number;
  /** Predicted smoothness C^r of φ from that count (−1: not even continuous). */
  readonly smoothness: number;
  /** Polynomials up to this degree lie in the span of the shifts of φ (factors − 1). */
  readonly polynomialDegree: number;
  /** Degree that S f reproduces with ξ_k = k + L/2: 1 when factors ≥ 2, else 0. */
  readonly reproductionDegree: number;
  /** S f preserves monotonicity and convexity: the symbol has at least two factors (N ≥ 5 − M). */
  readonly shapePreserving: boolean;
  /** The remaining factor q(z), coefficients from z^0, and its roots. */
  readonly remainder: Float64Array;
  readonly roots: readonly Complex[];
  /** Whether a paper proves total positivity for these parameters, and the reason in words. */
  readonly totalPositivity: { readonly proven: boolean; readonly reason: string };
}
