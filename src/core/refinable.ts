import { checkedIntegerValues } from './integerValues';
import { DYADIC_DESCENDING_RULES, QUOTIENT_DESCENDING_RULES } from './internal/generated/descendingRules';
import type { DescendingRun } from './internal/descendingRun';
import { checkFiniteOutput, checkInteger, checkOut } from './internal/limits';
import { checkOutputSize, checkWork } from './budgetChecks';
import { sequenceLength, subdivideToLevel, subdivisionStep } from './internal/step';
import { checkMask, phaseGrowth, supportLength } from './support';
import type { CheckedMask, Mask, Samples } from './types';

/** The M-adic grid x_i = offset + i / M^level for i = 0 … count−1. */
export function madicGrid(count: number, M: number, level: number, offset = 0): Float64Array {
  return gridInto(new Float64Array(count), M, level, offset);
}

/** Writes x_i = offset + i / M^level into x, rounding once: for M = 2^p it multiplies by the exact 2^(−p·level). */
function gridInto(x: Float64Array, M: number, level: number, offset: number): Float64Array {
  const grid = M ** level;
  const count = x.length;
  if (isPowerOfTwo(M) && offset === 0) {
    // i · 2^−p exactly, so adding the step to the last value gives the same double as the product.
    const step = 1 / grid;
    let value = 0;
    for (let i = 0; i < count; i = (i + 1) | 0) {
      x[i] = value;
      value += step;
    }
  } else if (isPowerOfTwo(M)) {
    const step = 1 / grid;
    let i = 0;
    for (; i + 1 < count; i += 2) {
      x[i] = offset + i * step;
      x[i + 1] = offset + (i + 1) * step;
    }
    if (i < count) x[i] = offset + i * step;
  } else {
    // Multiplying by a rounded M^−level would round twice; dividing by the exact M^level rounds once.
    for (let i = 0; i < count; i++) x[i] = offset + i / grid;
  }
  return x;
}

function isPowerOfTwo(M: number): boolean {
  return Number.isInteger(Math.log2(M));
}

/** Options of refinableValues: caller-owned arrays to write the samples into. */
export interface RefinableOptions {
  /** x and y of length phiSampleCount(mask, level), two arrays apart; they are overwritten and returned. */
  readonly out?: Samples | undefined;
}

/** φ(i / M^level) on [0, L], exact to rounding: the eigenvector at the integers, then refinement (18). */
export function refinableValues(mask: Mask, level: number, options: RefinableOptions = {}): Samples {
  return refinableSamples(checkMask(mask), level, options);
}

/** refinableValues of a mask its caller has checked. */
export function refinableSamples(mask: CheckedMask, level: number, options: RefinableOptions = {}): Samples {
  checkInteger(level, 'level', 0);
  const L = supportLength(mask);
  const M = mask.dilation;
  const count = phiSampleCount(mask, level);
  checkOutputSize(2 * count, `refinableValues at level ${level}`);
  checkWork(count * ((Math.ceil(mask.coefficients.length / M) * M) / (M - 1) + L + 1), `refinableValues at level ${level}`);
  const { out } = options;
  if (out !== undefined) {
    checkOut(out.x, count, []);
    checkOut(out.y, count, [out.x]);
  }
  const phi = checkedIntegerValues(mask);
  const x = out?.x ?? new Float64Array(count);
  const y = out?.y ?? new Float64Array(count);
  // The level-J cascade (count − L values, fewer when K/(M−1) is not whole) goes into y, and the stencil then runs
  // over y in place, reading zeros past the cascade's end. The levels before it fit, in turn, into two halves of x,
  // which the grid overwrites last, in the stencil's pass.
  const cascade = sequenceLength(1, mask, level, false);
  if (out !== undefined) y.fill(0, cascade);
  impulseCascadeInto(mask, level, x, y.subarray(0, cascade));
  stencilAndGrid(y, phi, x, M, level);
  if (!cascadeStaysFinite(mask, level)) checkFiniteOutput(y, `refinableValues at level ${level}`);
  return { x, y };
}

/** Samples that refinableValues(mask, level) gives: L·M^level + 1, on [0, L] at spacing M^−level. */
export function phiSampleCount(mask: Mask, level: number): number {
  return supportLength(mask) * mask.dilation ** level + 1;
}

/** Writes the unit impulse after `level` steps of (20) into `target`, using `scratch` for the steps before. */
function impulseCascadeInto(mask: CheckedMask, level: number, scratch: Float64Array, target: Float64Array): void {
  if (level === 0) {
    target[0] = 1;
    return;
  }
  const size = (j: number) => sequenceLength(1, mask, j, false);
  const last = size(level - 1);
  const before = level >= 2 ? size(level - 2) : 0;
  const halves = last + before <= scratch.length ? scratch : new Float64Array(last + before);
  let current: Float64Array = new Float64Array([1]);
  for (let j = 1; j < level; j++) {
    // Step level−1 lands in the first half, level−2 in the second, and so on back, alternately.
    const from = (level - 1 - j) % 2 === 0 ? 0 : last;
    current = subdivisionStep(current, mask, { dim: 1, closed: false, out: halves.subarray(from, from + size(j)) });
  }
  subdivisionStep(current, mask, { dim: 1, closed: false, out: target });
}

/** Whether every value of the cascade is surely finite: a step grows |values| at most by B = max_r Σ_t |a_(r+Mt)|. */
function cascadeStaysFinite(mask: CheckedMask, level: number): boolean {
  // The margin covers the rounding of each sum, a factor of at most (1 + 2^−52)^K per step, and the stencil's Σ |φ(t)|.
  return phaseGrowth(mask) ** level < 1e290;
}

/**
 * Replaces s by its limit stencil, value_j = Σ_u φ(u) s_(j−u) (docs/math.md, "Exact values at M-adic points"), with s zero
 * past its end (the zeros already there) and before its start (those terms left out), as
 * convolveRange computes it, and writes the grid x_j = j / M^level. Going down from the top, each value reads only
 * entries not yet replaced; the written-out rules write x_j in the same pass, and the grid below where they stop comes after.
 */
function stencilAndGrid(s: Float64Array, phi: Float64Array, x: Float64Array, M: number, level: number): void {
  let lo = 0;
  let hi = phi.length - 1;
  while (lo <= hi && phi[lo] === 0) lo++;
  while (hi >= lo && phi[hi] === 0) hi--;
  if (lo > hi) {
    s.fill(0);
    gridInto(x, M, level, 0);
    return;
  }
  const w = phi.subarray(lo, hi + 1);
  const top = s.length - 1;
  const full = Math.min(top + 1, hi);
  // x_j is written for j ≥ gridded.
  let gridded = s.length;
  // Values j ≥ hi have every term; below that the terms u > j fall before the start.
  if (top >= hi) {
    // The written-out rules take values in pairs; an odd one left at the bottom is done alone.
    const rule = (isPowerOfTwo(M) ? DYADIC_DESCENDING_RULES : QUOTIENT_DESCENDING_RULES)[w.length];
    const pairs = rule ? Math.floor((top - hi + 1) / 2) : 0;
    if (rule && pairs > 0) {
      gridded = top - 2 * pairs + 1;
      rule({ s, w, lo, top, bottom: gridded, x, grid: M ** level });
    }
    descendingTaps({ s, w, lo, top: top - 2 * pairs, bottom: hi });
  }
  for (let j = full - 1; j >= 0; j--) {
    let sum = 0;
    for (let t = 0; t < w.length && t + lo <= j; t++) sum += w[t]! * s[j - lo - t]!;
    s[j] = sum;
  }
  gridInto(x.subarray(0, gridded), M, level, 0);
}

/** s_j ← Σ_t w_t s_(j−lo−t) for j from `top` down to `bottom`, summed from t = 0 up, with a loop over the taps. */
function descendingTaps({ s, w, lo, top, bottom }: DescendingRun): void {
  for (let j = top; j >= bottom; j--) {
    let sum = 0;
    for (let t = 0, k = j - lo; t < w.length; t++, k--) sum += w[t]! * s[k]!;
    s[j] = sum;
  }
}

/**
 * The plain cascade iterate at `level`: the unit impulse subdivided `level` times, placed at i / M^level.
 * It converges to φ as the level grows, but is not exact at any level.
 */
export function cascadeIterate(given: Mask, level: number): Samples {
  const mask = checkMask(given);
  checkInteger(level, 'level', 0);
  const count = sequenceLength(1, mask, level, false);
  checkOutputSize(2 * count, `cascadeIterate at level ${level}`);
  checkWork(count * Math.ceil(mask.coefficients.length / mask.dilation), `cascadeIterate at level ${level}`);
  const y = subdivideToLevel(new Float64Array([1]), mask, level, { dim: 1, closed: false });
  if (!cascadeStaysFinite(mask, level)) checkFiniteOutput(y, `cascadeIterate at level ${level}`);
  return { x: madicGrid(y.length, mask.dilation, level), y };
}
