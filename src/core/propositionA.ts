import { coordinates, endFlag, leadingIndex, type Coordinates, type EndFlag } from './internal/endElimination';
import { totalPositivityOf } from './internal/totalPositivity';
import { bsplineDegree } from './masks/bspline';
import { checkMask, isSymmetric, supportLength } from './support';
import type { Mask } from './types';

/** Proposition A, inf b_i/b_j = 0 for every i ≠ j, as the values and the end limits decide it, or a theorem. */
export interface PropositionA {
  /** decided: every pair's infimum is 0 by the values and the end limits; theorem: the rest by `theorem`. */
  readonly verdict: 'holds' | 'fails' | 'undecided';
  readonly holds: boolean;
  /** What decided it, or exactly what could not be decided. */
  readonly reason: string;
  /** The pair that breaks it (fails) or that the numbers leave open (undecided); null when it holds. */
  readonly worst: { readonly i: number; readonly j: number; readonly inf: number } | null;
}

/** A theorem that proves Proposition A for this basis, for the pairs rounding leaves open. */
export interface PropositionATheorem {
  readonly reason: string;
}

/** A sampled ratio at or below this is 0; ratios are taken only where b_j is above RATIO_FLOOR of its peak. */
const ZERO_INF = 1e-9;
const RATIO_FLOOR = 1e-6;
/** A value below −NEGATIVE·(largest value) is negative, not rounding. */
const NEGATIVE = 1e-9;

type Limit = number | 'undecided';

/**
 * Proposition A for b = C·u on [α, β] sampled on a grid that contains α and β. A pair is settled by a sample where
 * b_i/b_j ≤ 1e-9 (b_i vanishes where b_j does not), else by the exact limits at α+ and β− (docs/math.md, "The exact
 * end limit"), each computed with a bound on its rounding. A limit that rounding cannot decide (C's entries grow like
 * m! for a B-spline of degree m) is never read as a failure: it is left to `theorem`, or reported as undecided.
 */
export function propositionA(mask: Mask, basis: readonly Float64Array[], C: readonly Float64Array[], theorem?: PropositionATheorem): PropositionA {
  const n = basis.length;
  if (n < 2) return { verdict: 'holds', holds: true, reason: 'There is one function, so no pair to compare.', worst: null };
  const negative = negativeValue(basis);
  if (negative) {
    const { i, value, j, inf } = negative;
    return fails(`b${i} takes the value ${value.toPrecision(3)} < 0 where b${j} > 0, so inf b${i}/b${j} < 0: the basis is not non-negative, hence not totally positive.`, { i, j, inf });
  }
  const ends = endLimits(mask, C);
  let open: { i: number; j: number; inf: number } | null = null;
  let broken: { i: number; j: number; inf: number } | null = null;
  for (let j = 0; j < n; j++) {
    const bj = basis[j]!;
    const peak = bj.reduce((m, v) => Math.max(m, v), 0);
    for (let i = 0; i < n; i++) {
      if (i === j) continue;
      const bi = basis[i]!;
      let sampled = Infinity;
      for (let g = 0; g < bj.length && sampled > ZERO_INF; g++) {
        // b_i is exactly 0 only off the supports of all its start functions, so 0 where b_j > 0 is no rounding.
        if (bi[g] === 0 && bj[g]! > 0) sampled = 0;
        else if (bj[g]! > RATIO_FLOOR * peak) sampled = Math.min(sampled, Math.max(0, bi[g]!) / bj[g]!);
      }
      if (sampled <= ZERO_INF) continue;
      const limits = ends ? [ends.left(i, j), ends.right(i, j)] : ['undecided' as const];
      const decided = limits.filter((v): v is number => v !== 'undecided');
      const inf = Math.min(sampled, ...decided);
      if (inf <= ZERO_INF) continue;
      // Under a theorem, end limits from C (whose entries may grow like m!) can disagree only through rounding.
      if (decided.length === limits.length && !theorem) {
        if (!broken || inf > broken.inf) broken = { i, j, inf };
      } else if (!open || inf > open.inf) open = { i, j, inf };
    }
  }
  if (broken) return fails(`inf b${broken.i}/b${broken.j} = ${broken.inf.toPrecision(3)} > 0, from the samples and both end limits, which stand clear of rounding.`, broken);
  if (!open) return { verdict: 'holds', holds: true, reason: 'Every pair is settled by the samples and the exact end limits.', worst: null };
  if (theorem) {
    const pair = `b${open.i}/b${open.j}`;
    return { verdict: 'holds', holds: true, reason: `${theorem.reason} In floating point the samples and end limits leave ${pair} open (infimum ≤ ${open.inf.toPrecision(3)}); the theorem gives 0.`, worst: null };
  }
  const why = ends
    ? `the end limits of b${open.i}/b${open.j} drown in rounding (the entries of C reach ${largestEntry(C).toPrecision(2)})`
    : 'the end matrix A0 has no real Schur form in floating point, so the end limits cannot be computed';
  return { verdict: 'undecided', holds: false, reason: `Undecided: ${why}, and no theorem covers this basis.`, worst: open };
}

/**
 * The theorem behind the B-basis that blendingBBasis builds for this mask, if one is proven: for a B-spline it is the
 * clamped B-spline basis; for a φ proven totally positive, Carnicer–Peña elimination gives the B-basis.
 */
export function bBasisTheorem(given: Mask): PropositionATheorem | undefined {
  const mask = checkMask(given);
  const degree = bsplineDegree(mask);
  if (degree !== null) {
    return { reason: `Holds by the theorem: the basis is the clamped B-spline basis of degree ${degree} (knot insertion), the normalized B-basis of its spline space.` };
  }
  const { proven, reason } = totalPositivityOf(mask);
  if (!proven) return undefined;
  return { reason: `Holds by the theorem: ${reason.charAt(0).toLowerCase()}${reason.slice(1).replace(/\.$/, '')}, so the start basis is totally positive and Carnicer–Peña elimination gives its B-basis.` };
}

function fails(reason: string, worst: { i: number; j: number; inf: number }): PropositionA {
  return { verdict: 'fails', holds: false, reason: `Fails: ${reason}`, worst };
}

/** A sample where some b_i is clearly negative, with a b_j that is positive there. */
function negativeValue(basis: readonly Float64Array[]): { i: number; value: number; j: number; inf: number } | null {
  const top = basis.reduce((m, b) => b.reduce((t, v) => Math.max(t, v), m), 0);
  for (let i = 0; i < basis.length; i++) {
    const bi = basis[i]!;
    for (let g = 0; g < bi.length; g++) {
      if (!(bi[g]! < -NEGATIVE * top)) continue;
      const j = basis.findIndex((b, k) => k !== i && b[g]! > 0);
      if (j >= 0) return { i, value: bi[g]!, j, inf: bi[g]! / basis[j]![g]! };
    }
  }
  return null;
}

/** lim b_i/b_j at α+ and β−, or undecided; null when A0 has no real Schur form in floating point. */
function endLimits(mask: Mask, C: readonly Float64Array[]): { left: (i: number, j: number) => Limit; right: (i: number, j: number) => Limit } | null {
  const L = supportLength(mask);
  const n = C.length;
  let leftFlag: EndFlag, rightFlag: EndFlag;
  try {
    leftFlag = endFlag(mask.coefficients, mask.dilation, L);
    rightFlag = isSymmetric(mask) ? leftFlag : endFlag(Float64Array.from(mask.coefficients).reverse(), mask.dilation, L);
  } catch {
    return null;
  }
  const left = C.map((row) => coordinates(Float64Array.from({ length: L }, (_, s) => row[L - 1 - s] ?? 0), leftFlag));
  const right = C.map((row) => coordinates(Float64Array.from({ length: L }, (_, s) => row[n - L + s] ?? 0), rightFlag));
  return { left: (i, j) => endLimit(left[i]!, left[j]!), right: (i, j) => endLimit(right[i]!, right[j]!) };
}

/**
 * lim (w_i·v)/(w_j·v) at an end: the coordinates before b_j's leading one are rounding for both, so b_i's first
 * clear one decides. A function with no clear coordinate is identically 0 near the end (w = 0) or undecided.
 */
function endLimit(bi: Coordinates, bj: Coordinates): Limit {
  const lj = leadingIndex(bj);
  if (lj < 0) return isZero(bj) ? Infinity : 'undecided';
  const li = leadingIndex(bi);
  if (li < 0) return isZero(bi) ? 0 : 'undecided';
  if (li > lj) return 0;
  if (li < lj) return Infinity;
  return Math.max(0, bi.value[lj]! / bj.value[lj]!);
}

function isZero({ value }: Coordinates): boolean {
  return value.every((v) => v === 0);
}

function largestEntry(C: readonly Float64Array[]): number {
  return C.reduce((m, row) => row.reduce((t, v) => Math.max(t, Math.abs(v)), m), 0);
}
