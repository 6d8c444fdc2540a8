import { blendingBBasis, makeMask, type Mask, type MaskSource, realSchur, refinableValues, supportLength } from '../../core/index';

export interface BBasisInput {
  readonly scheme: MaskSource;
  readonly alpha: number;
  readonly beta: number;
}

/** inf b_i / b_j over [α, β] for the pair that comes closest to breaking Proposition A (inf = 0 for i ≠ j). */
export interface PropositionA {
  readonly holds: boolean;
  /** The largest infimum over the pairs, and its pair; null when n = 1. */
  readonly worst: { readonly i: number; readonly j: number; readonly inf: number } | null;
}

export interface BBasisOutput {
  readonly n: number;
  readonly L: number;
  readonly x: Float64Array;
  /** The blending B-basis b_0 … b_(n−1) on the grid x. */
  readonly basis: readonly Float64Array[];
  /** The start basis u_j = φ(x − (α−L+1) − j), the shifted φ, on the same grid. */
  readonly shifted: readonly Float64Array[];
  /** max |Σ b_i − 1| on the grid. */
  readonly partitionError: number;
  /** max over i of |b_i(α) − δ_i0| and |b_i(β) − δ_i,n−1|. */
  readonly endPointError: number;
  /** min b_i on the grid (≥ 0 up to rounding for a totally positive basis). */
  readonly minimum: number;
  readonly propositionA: PropositionA;
}

const GRID_POINTS = 1024;
/** An infimum below this counts as 0; grid ratios are taken only where b_j is above RATIO_FLOOR. */
const ZERO_INF = 1e-9;
const RATIO_FLOOR = 1e-6;

/** The blending B-basis of a scheme's φ on [α, β] (second paper, §3), beside the shifted φ, with its checks. */
export function bbasis(input: BBasisInput): BBasisOutput {
  const { alpha, beta } = input;
  const mask = makeMask(input.scheme);
  const L = supportLength(mask);
  const M = mask.dilation;
  const level = Math.max(0, Math.min(12, Math.floor(Math.log(GRID_POINTS / (beta - alpha)) / Math.log(M))));
  const { x, basis, C } = blendingBBasis(mask, alpha, beta, level);
  const n = basis.length;
  const grow = M ** level;
  const phi = refinableValues(mask, level).y;
  const shifted = Array.from({ length: n }, (_, j) => Float64Array.from(x, (_, g) => phi[(L - 1 - j) * grow + g] ?? 0));

  let partitionError = 0;
  let minimum = Infinity;
  x.forEach((_, g) => {
    let sum = 0;
    for (const b of basis) {
      sum += b[g]!;
      minimum = Math.min(minimum, b[g]!);
    }
    partitionError = Math.max(partitionError, Math.abs(sum - 1));
  });
  const last = x.length - 1;
  const endPointError = basis.reduce(
    (worst, b, i) => Math.max(worst, Math.abs(b[0]! - (i === 0 ? 1 : 0)), Math.abs(b[last]! - (i === n - 1 ? 1 : 0))),
    0,
  );
  return { n, L, x, basis, shifted, partitionError, endPointError, minimum, propositionA: propositionA(mask, basis, C) };
}

/**
 * Proposition A: inf b_i/b_j = 0 for every i ≠ j. Each infimum is the smaller of the grid minimum (where b_j is clearly
 * positive) and the exact limits at α+ and β− (docs/math.md, "The exact end limit"), where both functions may vanish.
 */
export function propositionA(mask: Mask, basis: readonly Float64Array[], C: readonly Float64Array[]): PropositionA {
  const n = basis.length;
  if (n < 2) return { holds: true, worst: null };
  const L = supportLength(mask);
  const left = endCoordinates(mask, C.map((row) => Float64Array.from({ length: L }, (_, s) => row[L - 1 - s] ?? 0)));
  const right = endCoordinates(mask, C.map((row) => Float64Array.from({ length: L }, (_, s) => row[n - L + s] ?? 0)));
  let worst: { i: number; j: number; inf: number } | null = null;
  for (let j = 0; j < n; j++) {
    const bj = basis[j]!;
    const peak = bj.reduce((m, v) => Math.max(m, v), 0);
    for (let i = 0; i < n; i++) {
      if (i === j) continue;
      const bi = basis[i]!;
      let inf = Math.min(endLimit(left[i]!, left[j]!), endLimit(right[i]!, right[j]!));
      for (let g = 0; g < bj.length && inf > 0; g++) {
        if (bj[g]! > RATIO_FLOOR * peak) inf = Math.min(inf, Math.max(0, bi[g]!) / bj[g]!);
      }
      if (!worst || inf > worst.inf) worst = { i, j, inf };
    }
  }
  return { holds: worst!.inf <= ZERO_INF, worst };
}

/** A function near one end, w·v(y), in the Schur basis of A0: its coordinates w·q_k and the first one that is not 0. */
interface EndCoordinates {
  readonly value: Float64Array;
  readonly leading: number;
}

function endCoordinates(mask: Mask, weights: readonly Float64Array[]): EndCoordinates[] {
  const a = mask.coefficients;
  const M = mask.dilation;
  const L = weights[0]!.length;
  const A0 = Array.from({ length: L }, (_, t) => Float64Array.from({ length: L }, (_, s) => a[M * t - s] ?? 0));
  const { Q } = realSchur(A0);
  return weights.map((w) => {
    const size = Math.hypot(...w);
    const value = Float64Array.from({ length: L }, (_, k) => w.reduce((s, wt, t) => s + wt * Q[t]![k]!, 0));
    return { value, leading: size === 0 ? -1 : value.findIndex((v) => Math.abs(v) > 1e-8 * size) };
  });
}

/** lim b_i/b_j at an end: 0 if b_i vanishes to higher order, their leading coordinates' ratio if to the same; else ∞. */
function endLimit(bi: EndCoordinates, bj: EndCoordinates): number {
  if (bj.leading < 0) return Infinity;
  if (bi.leading < 0 || bi.leading > bj.leading) return 0;
  if (bi.leading < bj.leading) return Infinity;
  return Math.max(0, bi.value[bj.leading]! / bj.value[bj.leading]!);
}
