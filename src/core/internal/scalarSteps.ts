import type { InteriorStep, Phases } from './phases';

// One step of (20) on a sequence of numbers (dim 1) with M = 2 or 3 and phases of 2 … 5 taps,
// written out in full as in planarSteps.ts: a window of the last values in locals, each output a
// fixed dot product, written in order, two blocks a turn. Short phases are padded with a zero tap, so, as there, the
// caller must use these only on finite data.

/** The written-out interior step for dilation M and phase width W on numbers, if there is one. */
export function scalarInteriorStep(M: number, W: number): InteriorStep | undefined {
  return SCALAR[M]?.[W];
}

/** M = 2, phases of 2 taps. */
function scalar2x2(d: Float64Array, p: Phases, q0: number, q1: number, r: Float64Array): void {
  const w = p.weights;
  const a0 = w[0]!, a1 = w[1]!;
  const b0 = w[2]!, b1 = w[3]!;
  let v1 = d[q0 - 1]!;
  for (let s = q0, o = 2 * q0; s < q1; s += 2, o += 4) {
    const v0 = d[s]!, u = d[s + 1]!;
    r[o] = 0 + a0 * v0 + a1 * v1;
    r[o + 1] = 0 + b0 * v0 + b1 * v1;
    r[o + 2] = 0 + a0 * u + a1 * v0;
    r[o + 3] = 0 + b0 * u + b1 * v0;
    v1 = u;
  }
}

/** M = 2, phases of 3 taps. */
function scalar2x3(d: Float64Array, p: Phases, q0: number, q1: number, r: Float64Array): void {
  const w = p.weights;
  const a0 = w[0]!, a1 = w[1]!, a2 = w[2]!;
  const b0 = w[3]!, b1 = w[4]!, b2 = w[5]!;
  let v1 = d[q0 - 1]!, v2 = d[q0 - 2]!;
  for (let s = q0, o = 2 * q0; s < q1; s += 2, o += 4) {
    const v0 = d[s]!, u = d[s + 1]!;
    r[o] = 0 + a0 * v0 + a1 * v1 + a2 * v2;
    r[o + 1] = 0 + b0 * v0 + b1 * v1 + b2 * v2;
    r[o + 2] = 0 + a0 * u + a1 * v0 + a2 * v1;
    r[o + 3] = 0 + b0 * u + b1 * v0 + b2 * v1;
    v2 = v0; v1 = u;
  }
}

/** M = 2, phases of 4 taps. */
function scalar2x4(d: Float64Array, p: Phases, q0: number, q1: number, r: Float64Array): void {
  const w = p.weights;
  const a0 = w[0]!, a1 = w[1]!, a2 = w[2]!, a3 = w[3]!;
  const b0 = w[4]!, b1 = w[5]!, b2 = w[6]!, b3 = w[7]!;
  let v1 = d[q0 - 1]!, v2 = d[q0 - 2]!, v3 = d[q0 - 3]!;
  for (let s = q0, o = 2 * q0; s < q1; s += 2, o += 4) {
    const v0 = d[s]!, u = d[s + 1]!;
    r[o] = 0 + a0 * v0 + a1 * v1 + a2 * v2 + a3 * v3;
    r[o + 1] = 0 + b0 * v0 + b1 * v1 + b2 * v2 + b3 * v3;
    r[o + 2] = 0 + a0 * u + a1 * v0 + a2 * v1 + a3 * v2;
    r[o + 3] = 0 + b0 * u + b1 * v0 + b2 * v1 + b3 * v2;
    v3 = v1; v2 = v0; v1 = u;
  }
}

/** M = 2, phases of 5 taps. */
function scalar2x5(d: Float64Array, p: Phases, q0: number, q1: number, r: Float64Array): void {
  const w = p.weights;
  const a0 = w[0]!, a1 = w[1]!, a2 = w[2]!, a3 = w[3]!, a4 = w[4]!;
  const b0 = w[5]!, b1 = w[6]!, b2 = w[7]!, b3 = w[8]!, b4 = w[9]!;
  let v1 = d[q0 - 1]!, v2 = d[q0 - 2]!, v3 = d[q0 - 3]!, v4 = d[q0 - 4]!;
  for (let s = q0, o = 2 * q0; s < q1; s += 2, o += 4) {
    const v0 = d[s]!, u = d[s + 1]!;
    r[o] = 0 + a0 * v0 + a1 * v1 + a2 * v2 + a3 * v3 + a4 * v4;
    r[o + 1] = 0 + b0 * v0 + b1 * v1 + b2 * v2 + b3 * v3 + b4 * v4;
    r[o + 2] = 0 + a0 * u + a1 * v0 + a2 * v1 + a3 * v2 + a4 * v3;
    r[o + 3] = 0 + b0 * u + b1 * v0 + b2 * v1 + b3 * v2 + b4 * v3;
    v4 = v2; v3 = v1; v2 = v0; v1 = u;
  }
}

/** M = 3, phases of 2 taps. */
function scalar3x2(d: Float64Array, p: Phases, q0: number, q1: number, r: Float64Array): void {
  const w = p.weights;
  const a0 = w[0]!, a1 = w[1]!;
  const b0 = w[2]!, b1 = w[3]!;
  const c0 = w[4]!, c1 = w[5]!;
  let v1 = d[q0 - 1]!;
  for (let s = q0, o = 3 * q0; s < q1; s += 2, o += 6) {
    const v0 = d[s]!, u = d[s + 1]!;
    r[o] = 0 + a0 * v0 + a1 * v1;
    r[o + 1] = 0 + b0 * v0 + b1 * v1;
    r[o + 2] = 0 + c0 * v0 + c1 * v1;
    r[o + 3] = 0 + a0 * u + a1 * v0;
    r[o + 4] = 0 + b0 * u + b1 * v0;
    r[o + 5] = 0 + c0 * u + c1 * v0;
    v1 = u;
  }
}

/** M = 3, phases of 3 taps. */
function scalar3x3(d: Float64Array, p: Phases, q0: number, q1: number, r: Float64Array): void {
  const w = p.weights;
  const a0 = w[0]!, a1 = w[1]!, a2 = w[2]!;
  const b0 = w[3]!, b1 = w[4]!, b2 = w[5]!;
  const c0 = w[6]!, c1 = w[7]!, c2 = w[8]!;
  let v1 = d[q0 - 1]!, v2 = d[q0 - 2]!;
  for (let s = q0, o = 3 * q0; s < q1; s += 2, o += 6) {
    const v0 = d[s]!, u = d[s + 1]!;
    r[o] = 0 + a0 * v0 + a1 * v1 + a2 * v2;
    r[o + 1] = 0 + b0 * v0 + b1 * v1 + b2 * v2;
    r[o + 2] = 0 + c0 * v0 + c1 * v1 + c2 * v2;
    r[o + 3] = 0 + a0 * u + a1 * v0 + a2 * v1;
    r[o + 4] = 0 + b0 * u + b1 * v0 + b2 * v1;
    r[o + 5] = 0 + c0 * u + c1 * v0 + c2 * v1;
    v2 = v0; v1 = u;
  }
}

/** M = 3, phases of 4 taps. */
function scalar3x4(d: Float64Array, p: Phases, q0: number, q1: number, r: Float64Array): void {
  const w = p.weights;
  const a0 = w[0]!, a1 = w[1]!, a2 = w[2]!, a3 = w[3]!;
  const b0 = w[4]!, b1 = w[5]!, b2 = w[6]!, b3 = w[7]!;
  const c0 = w[8]!, c1 = w[9]!, c2 = w[10]!, c3 = w[11]!;
  let v1 = d[q0 - 1]!, v2 = d[q0 - 2]!, v3 = d[q0 - 3]!;
  for (let s = q0, o = 3 * q0; s < q1; s += 2, o += 6) {
    const v0 = d[s]!, u = d[s + 1]!;
    r[o] = 0 + a0 * v0 + a1 * v1 + a2 * v2 + a3 * v3;
    r[o + 1] = 0 + b0 * v0 + b1 * v1 + b2 * v2 + b3 * v3;
    r[o + 2] = 0 + c0 * v0 + c1 * v1 + c2 * v2 + c3 * v3;
    r[o + 3] = 0 + a0 * u + a1 * v0 + a2 * v1 + a3 * v2;
    r[o + 4] = 0 + b0 * u + b1 * v0 + b2 * v1 + b3 * v2;
    r[o + 5] = 0 + c0 * u + c1 * v0 + c2 * v1 + c3 * v2;
    v3 = v1; v2 = v0; v1 = u;
  }
}

/** M = 3, phases of 5 taps. */
function scalar3x5(d: Float64Array, p: Phases, q0: number, q1: number, r: Float64Array): void {
  const w = p.weights;
  const a0 = w[0]!, a1 = w[1]!, a2 = w[2]!, a3 = w[3]!, a4 = w[4]!;
  const b0 = w[5]!, b1 = w[6]!, b2 = w[7]!, b3 = w[8]!, b4 = w[9]!;
  const c0 = w[10]!, c1 = w[11]!, c2 = w[12]!, c3 = w[13]!, c4 = w[14]!;
  let v1 = d[q0 - 1]!, v2 = d[q0 - 2]!, v3 = d[q0 - 3]!, v4 = d[q0 - 4]!;
  for (let s = q0, o = 3 * q0; s < q1; s += 2, o += 6) {
    const v0 = d[s]!, u = d[s + 1]!;
    r[o] = 0 + a0 * v0 + a1 * v1 + a2 * v2 + a3 * v3 + a4 * v4;
    r[o + 1] = 0 + b0 * v0 + b1 * v1 + b2 * v2 + b3 * v3 + b4 * v4;
    r[o + 2] = 0 + c0 * v0 + c1 * v1 + c2 * v2 + c3 * v3 + c4 * v4;
    r[o + 3] = 0 + a0 * u + a1 * v0 + a2 * v1 + a3 * v2 + a4 * v3;
    r[o + 4] = 0 + b0 * u + b1 * v0 + b2 * v1 + b3 * v2 + b4 * v3;
    r[o + 5] = 0 + c0 * u + c1 * v0 + c2 * v1 + c3 * v2 + c4 * v3;
    v4 = v2; v3 = v1; v2 = v0; v1 = u;
  }
}

const SCALAR: Readonly<Record<number, Readonly<Record<number, InteriorStep>>>> = {
  2: { 2: scalar2x2, 3: scalar2x3, 4: scalar2x4, 5: scalar2x5 },
  3: { 2: scalar3x2, 3: scalar3x3, 4: scalar3x4, 5: scalar3x5 },
};
