import type { InteriorStep, Phases } from './phases';

// One step of (20) on planar points with M = 2 or 3 and phases of 2 … 5 taps, written out in full:
// each output vector of block q is one fixed dot product over a window of the last vectors, carried
// in locals, so that each vector is read once and the output is written in order; two blocks a
// turn halve the loop's own cost. Every phase is
// taken at the full width; a phase one tap short has a zero in its last slot (see phasesOf), which
// adds an exact ±0 for finite points, so the caller must use these only on finite data.

/** The written-out interior step for dilation M and phase width W on planar points, if there is one. */
export function planarInteriorStep(M: number, W: number): InteriorStep | undefined {
  return PLANAR[M]?.[W];
}

/** M = 2, phases of 2 taps. */
function planar2x2(d: Float64Array, p: Phases, q0: number, q1: number, r: Float64Array): void {
  const w = p.weights;
  const a0 = w[0]!, a1 = w[1]!;
  const b0 = w[2]!, b1 = w[3]!;
  let x1 = d[2 * q0 - 2]!, y1 = d[2 * q0 - 1]!;
  for (let s = 2 * q0, o = 4 * q0, end = 2 * q1; s < end; s += 4, o += 8) {
    const x0 = d[s]!, y0 = d[s + 1]!, X = d[s + 2]!, Y = d[s + 3]!;
    r[o] = 0 + a0 * x0 + a1 * x1;
    r[o + 1] = 0 + a0 * y0 + a1 * y1;
    r[o + 2] = 0 + b0 * x0 + b1 * x1;
    r[o + 3] = 0 + b0 * y0 + b1 * y1;
    r[o + 4] = 0 + a0 * X + a1 * x0;
    r[o + 5] = 0 + a0 * Y + a1 * y0;
    r[o + 6] = 0 + b0 * X + b1 * x0;
    r[o + 7] = 0 + b0 * Y + b1 * y0;
    x1 = X; y1 = Y;
  }
}

/** M = 2, phases of 3 taps. */
function planar2x3(d: Float64Array, p: Phases, q0: number, q1: number, r: Float64Array): void {
  const w = p.weights;
  const a0 = w[0]!, a1 = w[1]!, a2 = w[2]!;
  const b0 = w[3]!, b1 = w[4]!, b2 = w[5]!;
  let x1 = d[2 * q0 - 2]!, y1 = d[2 * q0 - 1]!, x2 = d[2 * q0 - 4]!, y2 = d[2 * q0 - 3]!;
  for (let s = 2 * q0, o = 4 * q0, end = 2 * q1; s < end; s += 4, o += 8) {
    const x0 = d[s]!, y0 = d[s + 1]!, X = d[s + 2]!, Y = d[s + 3]!;
    r[o] = 0 + a0 * x0 + a1 * x1 + a2 * x2;
    r[o + 1] = 0 + a0 * y0 + a1 * y1 + a2 * y2;
    r[o + 2] = 0 + b0 * x0 + b1 * x1 + b2 * x2;
    r[o + 3] = 0 + b0 * y0 + b1 * y1 + b2 * y2;
    r[o + 4] = 0 + a0 * X + a1 * x0 + a2 * x1;
    r[o + 5] = 0 + a0 * Y + a1 * y0 + a2 * y1;
    r[o + 6] = 0 + b0 * X + b1 * x0 + b2 * x1;
    r[o + 7] = 0 + b0 * Y + b1 * y0 + b2 * y1;
    x2 = x0; y2 = y0; x1 = X; y1 = Y;
  }
}

/** M = 2, phases of 4 taps. */
function planar2x4(d: Float64Array, p: Phases, q0: number, q1: number, r: Float64Array): void {
  const w = p.weights;
  const a0 = w[0]!, a1 = w[1]!, a2 = w[2]!, a3 = w[3]!;
  const b0 = w[4]!, b1 = w[5]!, b2 = w[6]!, b3 = w[7]!;
  let x1 = d[2 * q0 - 2]!, y1 = d[2 * q0 - 1]!, x2 = d[2 * q0 - 4]!, y2 = d[2 * q0 - 3]!, x3 = d[2 * q0 - 6]!, y3 = d[2 * q0 - 5]!;
  for (let s = 2 * q0, o = 4 * q0, end = 2 * q1; s < end; s += 4, o += 8) {
    const x0 = d[s]!, y0 = d[s + 1]!, X = d[s + 2]!, Y = d[s + 3]!;
    r[o] = 0 + a0 * x0 + a1 * x1 + a2 * x2 + a3 * x3;
    r[o + 1] = 0 + a0 * y0 + a1 * y1 + a2 * y2 + a3 * y3;
    r[o + 2] = 0 + b0 * x0 + b1 * x1 + b2 * x2 + b3 * x3;
    r[o + 3] = 0 + b0 * y0 + b1 * y1 + b2 * y2 + b3 * y3;
    r[o + 4] = 0 + a0 * X + a1 * x0 + a2 * x1 + a3 * x2;
    r[o + 5] = 0 + a0 * Y + a1 * y0 + a2 * y1 + a3 * y2;
    r[o + 6] = 0 + b0 * X + b1 * x0 + b2 * x1 + b3 * x2;
    r[o + 7] = 0 + b0 * Y + b1 * y0 + b2 * y1 + b3 * y2;
    x3 = x1; y3 = y1; x2 = x0; y2 = y0; x1 = X; y1 = Y;
  }
}

/** M = 2, phases of 5 taps. */
function planar2x5(d: Float64Array, p: Phases, q0: number, q1: number, r: Float64Array): void {
  const w = p.weights;
  const a0 = w[0]!, a1 = w[1]!, a2 = w[2]!, a3 = w[3]!, a4 = w[4]!;
  const b0 = w[5]!, b1 = w[6]!, b2 = w[7]!, b3 = w[8]!, b4 = w[9]!;
  let x1 = d[2 * q0 - 2]!, y1 = d[2 * q0 - 1]!, x2 = d[2 * q0 - 4]!, y2 = d[2 * q0 - 3]!, x3 = d[2 * q0 - 6]!, y3 = d[2 * q0 - 5]!, x4 = d[2 * q0 - 8]!, y4 = d[2 * q0 - 7]!;
  for (let s = 2 * q0, o = 4 * q0, end = 2 * q1; s < end; s += 4, o += 8) {
    const x0 = d[s]!, y0 = d[s + 1]!, X = d[s + 2]!, Y = d[s + 3]!;
    r[o] = 0 + a0 * x0 + a1 * x1 + a2 * x2 + a3 * x3 + a4 * x4;
    r[o + 1] = 0 + a0 * y0 + a1 * y1 + a2 * y2 + a3 * y3 + a4 * y4;
    r[o + 2] = 0 + b0 * x0 + b1 * x1 + b2 * x2 + b3 * x3 + b4 * x4;
    r[o + 3] = 0 + b0 * y0 + b1 * y1 + b2 * y2 + b3 * y3 + b4 * y4;
    r[o + 4] = 0 + a0 * X + a1 * x0 + a2 * x1 + a3 * x2 + a4 * x3;
    r[o + 5] = 0 + a0 * Y + a1 * y0 + a2 * y1 + a3 * y2 + a4 * y3;
    r[o + 6] = 0 + b0 * X + b1 * x0 + b2 * x1 + b3 * x2 + b4 * x3;
    r[o + 7] = 0 + b0 * Y + b1 * y0 + b2 * y1 + b3 * y2 + b4 * y3;
    x4 = x2; y4 = y2; x3 = x1; y3 = y1; x2 = x0; y2 = y0; x1 = X; y1 = Y;
  }
}

/** M = 3, phases of 2 taps. */
function planar3x2(d: Float64Array, p: Phases, q0: number, q1: number, r: Float64Array): void {
  const w = p.weights;
  const a0 = w[0]!, a1 = w[1]!;
  const b0 = w[2]!, b1 = w[3]!;
  const c0 = w[4]!, c1 = w[5]!;
  let x1 = d[2 * q0 - 2]!, y1 = d[2 * q0 - 1]!;
  for (let s = 2 * q0, o = 6 * q0, end = 2 * q1; s < end; s += 4, o += 12) {
    const x0 = d[s]!, y0 = d[s + 1]!, X = d[s + 2]!, Y = d[s + 3]!;
    r[o] = 0 + a0 * x0 + a1 * x1;
    r[o + 1] = 0 + a0 * y0 + a1 * y1;
    r[o + 2] = 0 + b0 * x0 + b1 * x1;
    r[o + 3] = 0 + b0 * y0 + b1 * y1;
    r[o + 4] = 0 + c0 * x0 + c1 * x1;
    r[o + 5] = 0 + c0 * y0 + c1 * y1;
    r[o + 6] = 0 + a0 * X + a1 * x0;
    r[o + 7] = 0 + a0 * Y + a1 * y0;
    r[o + 8] = 0 + b0 * X + b1 * x0;
    r[o + 9] = 0 + b0 * Y + b1 * y0;
    r[o + 10] = 0 + c0 * X + c1 * x0;
    r[o + 11] = 0 + c0 * Y + c1 * y0;
    x1 = X; y1 = Y;
  }
}

/** M = 3, phases of 3 taps. */
function planar3x3(d: Float64Array, p: Phases, q0: number, q1: number, r: Float64Array): void {
  const w = p.weights;
  const a0 = w[0]!, a1 = w[1]!, a2 = w[2]!;
  const b0 = w[3]!, b1 = w[4]!, b2 = w[5]!;
  const c0 = w[6]!, c1 = w[7]!, c2 = w[8]!;
  let x1 = d[2 * q0 - 2]!, y1 = d[2 * q0 - 1]!, x2 = d[2 * q0 - 4]!, y2 = d[2 * q0 - 3]!;
  for (let s = 2 * q0, o = 6 * q0, end = 2 * q1; s < end; s += 4, o += 12) {
    const x0 = d[s]!, y0 = d[s + 1]!, X = d[s + 2]!, Y = d[s + 3]!;
    r[o] = 0 + a0 * x0 + a1 * x1 + a2 * x2;
    r[o + 1] = 0 + a0 * y0 + a1 * y1 + a2 * y2;
    r[o + 2] = 0 + b0 * x0 + b1 * x1 + b2 * x2;
    r[o + 3] = 0 + b0 * y0 + b1 * y1 + b2 * y2;
    r[o + 4] = 0 + c0 * x0 + c1 * x1 + c2 * x2;
    r[o + 5] = 0 + c0 * y0 + c1 * y1 + c2 * y2;
    r[o + 6] = 0 + a0 * X + a1 * x0 + a2 * x1;
    r[o + 7] = 0 + a0 * Y + a1 * y0 + a2 * y1;
    r[o + 8] = 0 + b0 * X + b1 * x0 + b2 * x1;
    r[o + 9] = 0 + b0 * Y + b1 * y0 + b2 * y1;
    r[o + 10] = 0 + c0 * X + c1 * x0 + c2 * x1;
    r[o + 11] = 0 + c0 * Y + c1 * y0 + c2 * y1;
    x2 = x0; y2 = y0; x1 = X; y1 = Y;
  }
}

/** M = 3, phases of 4 taps. */
function planar3x4(d: Float64Array, p: Phases, q0: number, q1: number, r: Float64Array): void {
  const w = p.weights;
  const a0 = w[0]!, a1 = w[1]!, a2 = w[2]!, a3 = w[3]!;
  const b0 = w[4]!, b1 = w[5]!, b2 = w[6]!, b3 = w[7]!;
  const c0 = w[8]!, c1 = w[9]!, c2 = w[10]!, c3 = w[11]!;
  let x1 = d[2 * q0 - 2]!, y1 = d[2 * q0 - 1]!, x2 = d[2 * q0 - 4]!, y2 = d[2 * q0 - 3]!, x3 = d[2 * q0 - 6]!, y3 = d[2 * q0 - 5]!;
  for (let s = 2 * q0, o = 6 * q0, end = 2 * q1; s < end; s += 4, o += 12) {
    const x0 = d[s]!, y0 = d[s + 1]!, X = d[s + 2]!, Y = d[s + 3]!;
    r[o] = 0 + a0 * x0 + a1 * x1 + a2 * x2 + a3 * x3;
    r[o + 1] = 0 + a0 * y0 + a1 * y1 + a2 * y2 + a3 * y3;
    r[o + 2] = 0 + b0 * x0 + b1 * x1 + b2 * x2 + b3 * x3;
    r[o + 3] = 0 + b0 * y0 + b1 * y1 + b2 * y2 + b3 * y3;
    r[o + 4] = 0 + c0 * x0 + c1 * x1 + c2 * x2 + c3 * x3;
    r[o + 5] = 0 + c0 * y0 + c1 * y1 + c2 * y2 + c3 * y3;
    r[o + 6] = 0 + a0 * X + a1 * x0 + a2 * x1 + a3 * x2;
    r[o + 7] = 0 + a0 * Y + a1 * y0 + a2 * y1 + a3 * y2;
    r[o + 8] = 0 + b0 * X + b1 * x0 + b2 * x1 + b3 * x2;
    r[o + 9] = 0 + b0 * Y + b1 * y0 + b2 * y1 + b3 * y2;
    r[o + 10] = 0 + c0 * X + c1 * x0 + c2 * x1 + c3 * x2;
    r[o + 11] = 0 + c0 * Y + c1 * y0 + c2 * y1 + c3 * y2;
    x3 = x1; y3 = y1; x2 = x0; y2 = y0; x1 = X; y1 = Y;
  }
}

/** M = 3, phases of 5 taps. */
function planar3x5(d: Float64Array, p: Phases, q0: number, q1: number, r: Float64Array): void {
  const w = p.weights;
  const a0 = w[0]!, a1 = w[1]!, a2 = w[2]!, a3 = w[3]!, a4 = w[4]!;
  const b0 = w[5]!, b1 = w[6]!, b2 = w[7]!, b3 = w[8]!, b4 = w[9]!;
  const c0 = w[10]!, c1 = w[11]!, c2 = w[12]!, c3 = w[13]!, c4 = w[14]!;
  let x1 = d[2 * q0 - 2]!, y1 = d[2 * q0 - 1]!, x2 = d[2 * q0 - 4]!, y2 = d[2 * q0 - 3]!, x3 = d[2 * q0 - 6]!, y3 = d[2 * q0 - 5]!, x4 = d[2 * q0 - 8]!, y4 = d[2 * q0 - 7]!;
  for (let s = 2 * q0, o = 6 * q0, end = 2 * q1; s < end; s += 4, o += 12) {
    const x0 = d[s]!, y0 = d[s + 1]!, X = d[s + 2]!, Y = d[s + 3]!;
    r[o] = 0 + a0 * x0 + a1 * x1 + a2 * x2 + a3 * x3 + a4 * x4;
    r[o + 1] = 0 + a0 * y0 + a1 * y1 + a2 * y2 + a3 * y3 + a4 * y4;
    r[o + 2] = 0 + b0 * x0 + b1 * x1 + b2 * x2 + b3 * x3 + b4 * x4;
    r[o + 3] = 0 + b0 * y0 + b1 * y1 + b2 * y2 + b3 * y3 + b4 * y4;
    r[o + 4] = 0 + c0 * x0 + c1 * x1 + c2 * x2 + c3 * x3 + c4 * x4;
    r[o + 5] = 0 + c0 * y0 + c1 * y1 + c2 * y2 + c3 * y3 + c4 * y4;
    r[o + 6] = 0 + a0 * X + a1 * x0 + a2 * x1 + a3 * x2 + a4 * x3;
    r[o + 7] = 0 + a0 * Y + a1 * y0 + a2 * y1 + a3 * y2 + a4 * y3;
    r[o + 8] = 0 + b0 * X + b1 * x0 + b2 * x1 + b3 * x2 + b4 * x3;
    r[o + 9] = 0 + b0 * Y + b1 * y0 + b2 * y1 + b3 * y2 + b4 * y3;
    r[o + 10] = 0 + c0 * X + c1 * x0 + c2 * x1 + c3 * x2 + c4 * x3;
    r[o + 11] = 0 + c0 * Y + c1 * y0 + c2 * y1 + c3 * y2 + c4 * y3;
    x4 = x2; y4 = y2; x3 = x1; y3 = y1; x2 = x0; y2 = y0; x1 = X; y1 = Y;
  }
}

const PLANAR: Readonly<Record<number, Readonly<Record<number, InteriorStep>>>> = {
  2: { 2: planar2x2, 3: planar2x3, 4: planar2x4, 5: planar2x5 },
  3: { 2: planar3x2, 3: planar3x3, 4: planar3x4, 5: planar3x5 },
};
