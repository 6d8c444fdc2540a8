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
