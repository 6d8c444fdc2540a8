// One phase of a step of (20) at a time, for any dilation: each rule is a loop over the output
// vectors of that phase (stepping by M), a fixed dot product for its tap count. subdivisionStep
// falls back on these where no written-out step fits, and convolveRange uses them with M = 1.

/**
 * One phase on planar points: result[o] = Σ_t w_t P_(q−t) for s = 2q from `s` to `end`, o stepping by
 * `step`. The sums run from t = 0 up, starting at +0, exactly as in (20); windows of the last vectors
 * are carried in locals so that each vector is read once.
 */
export type PlanarRule = (
  data: Float64Array, w: Float64Array, b: number, taps: number, s: number, end: number, o: number, step: number, result: Float64Array,
) => void;

/** The planar rule for any tap count, with an inner loop over the taps. */
export function planarTaps(data: Float64Array, w: Float64Array, b: number, taps: number, s: number, end: number, o: number, step: number, result: Float64Array): void {
  for (; s < end; s += 2, o += step) {
    let x = 0;
    let y = 0;
    for (let t = 0, k = s; t < taps; t++, k -= 2) {
      x += w[b + t]! * data[k]!;
      y += w[b + t]! * data[k + 1]!;
    }
    result[o] = x;
    result[o + 1] = y;
  }
}

/** Planar rules written out for 1 … 5 taps, indexed by the tap count. */
export const PLANAR_RULES: readonly (PlanarRule | undefined)[] = [
  undefined,
  (d, w, b, _, s, end, o, step, r) => {
    const w0 = w[b]!;
    for (; s < end; s += 2, o += step) {
      r[o] = 0 + w0 * d[s]!;
      r[o + 1] = 0 + w0 * d[s + 1]!;
    }
  },
  (d, w, b, _, s, end, o, step, r) => {
    const w0 = w[b]!, w1 = w[b + 1]!;
    let x1 = d[s - 2]!, y1 = d[s - 1]!;
    for (; s < end; s += 2, o += step) {
      const x0 = d[s]!, y0 = d[s + 1]!;
      r[o] = 0 + w0 * x0 + w1 * x1;
      r[o + 1] = 0 + w0 * y0 + w1 * y1;
      x1 = x0; y1 = y0;
    }
  },
  (d, w, b, _, s, end, o, step, r) => {
    const w0 = w[b]!, w1 = w[b + 1]!, w2 = w[b + 2]!;
    let x1 = d[s - 2]!, y1 = d[s - 1]!, x2 = d[s - 4]!, y2 = d[s - 3]!;
    for (; s < end; s += 2, o += step) {
      const x0 = d[s]!, y0 = d[s + 1]!;
      r[o] = 0 + w0 * x0 + w1 * x1 + w2 * x2;
      r[o + 1] = 0 + w0 * y0 + w1 * y1 + w2 * y2;
      x2 = x1; y2 = y1; x1 = x0; y1 = y0;
    }
  },
  (d, w, b, _, s, end, o, step, r) => {
    const w0 = w[b]!, w1 = w[b + 1]!, w2 = w[b + 2]!, w3 = w[b + 3]!;
    let x1 = d[s - 2]!, y1 = d[s - 1]!, x2 = d[s - 4]!, y2 = d[s - 3]!, x3 = d[s - 6]!, y3 = d[s - 5]!;
    for (; s < end; s += 2, o += step) {
      const x0 = d[s]!, y0 = d[s + 1]!;
      r[o] = 0 + w0 * x0 + w1 * x1 + w2 * x2 + w3 * x3;
      r[o + 1] = 0 + w0 * y0 + w1 * y1 + w2 * y2 + w3 * y3;
      x3 = x2; y3 = y2; x2 = x1; y2 = y1; x1 = x0; y1 = y0;
    }
  },
  (d, w, b, _, s, end, o, step, r) => {
    const w0 = w[b]!, w1 = w[b + 1]!, w2 = w[b + 2]!, w3 = w[b + 3]!, w4 = w[b + 4]!;
    let x1 = d[s - 2]!, y1 = d[s - 1]!, x2 = d[s - 4]!, y2 = d[s - 3]!, x3 = d[s - 6]!, y3 = d[s - 5]!, x4 = d[s - 8]!, y4 = d[s - 7]!;
    for (; s < end; s += 2, o += step) {
      const x0 = d[s]!, y0 = d[s + 1]!;
      r[o] = 0 + w0 * x0 + w1 * x1 + w2 * x2 + w3 * x3 + w4 * x4;
      r[o + 1] = 0 + w0 * y0 + w1 * y1 + w2 * y2 + w3 * y3 + w4 * y4;
      x4 = x3; y4 = y3; x3 = x2; y3 = y2; x2 = x1; y2 = y1; x1 = x0; y1 = y0;
    }
  },
];

/** One phase on one component: result[o] = Σ_t w_t data[s − t·stride], s stepping by stride, o by `step`. */
export type ScalarRule = (
  data: Float64Array, w: Float64Array, b: number, taps: number, s: number, end: number, stride: number, o: number, step: number, result: Float64Array,
) => void;

/** The one-component rule for any tap count, with an inner loop over the taps. */
export function scalarTaps(data: Float64Array, w: Float64Array, b: number, taps: number, s: number, end: number, stride: number, o: number, step: number, result: Float64Array): void {
  for (; s < end; s += stride, o += step) {
    let sum = 0;
    for (let t = 0, k = s; t < taps; t++, k -= stride) sum += w[b + t]! * data[k]!;
    result[o] = sum;
  }
}

/** One-component rules written out for 1 … 5 taps, indexed by the tap count. */
export const SCALAR_RULES: readonly (ScalarRule | undefined)[] = [
  undefined,
  (d, w, b, _, s, end, z, o, step, r) => {
    const w0 = w[b]!;
    for (; s < end; s += z, o += step) r[o] = 0 + w0 * d[s]!;
  },
  (d, w, b, _, s, end, z, o, step, r) => {
    const w0 = w[b]!, w1 = w[b + 1]!;
    let v1 = d[s - z]!;
    for (; s < end; s += z, o += step) {
      const v0 = d[s]!;
      r[o] = 0 + w0 * v0 + w1 * v1;
      v1 = v0;
    }
  },
  (d, w, b, _, s, end, z, o, step, r) => {
    const w0 = w[b]!, w1 = w[b + 1]!, w2 = w[b + 2]!;
    let v1 = d[s - z]!, v2 = d[s - 2 * z]!;
    for (; s < end; s += z, o += step) {
      const v0 = d[s]!;
      r[o] = 0 + w0 * v0 + w1 * v1 + w2 * v2;
      v2 = v1; v1 = v0;
    }
  },
  (d, w, b, _, s, end, z, o, step, r) => {
    const w0 = w[b]!, w1 = w[b + 1]!, w2 = w[b + 2]!, w3 = w[b + 3]!;
    let v1 = d[s - z]!, v2 = d[s - 2 * z]!, v3 = d[s - 3 * z]!;
    for (; s < end; s += z, o += step) {
      const v0 = d[s]!;
      r[o] = 0 + w0 * v0 + w1 * v1 + w2 * v2 + w3 * v3;
      v3 = v2; v2 = v1; v1 = v0;
    }
  },
  (d, w, b, _, s, end, z, o, step, r) => {
    const w0 = w[b]!, w1 = w[b + 1]!, w2 = w[b + 2]!, w3 = w[b + 3]!, w4 = w[b + 4]!;
    let v1 = d[s - z]!, v2 = d[s - 2 * z]!, v3 = d[s - 3 * z]!, v4 = d[s - 4 * z]!;
    for (; s < end; s += z, o += step) {
      const v0 = d[s]!;
      r[o] = 0 + w0 * v0 + w1 * v1 + w2 * v2 + w3 * v3 + w4 * v4;
      v4 = v3; v3 = v2; v2 = v1; v1 = v0;
    }
  },
];

