import { blockValues } from './internal/blendingCurve';
import { clampedBBasisBlocks } from './internal/clampedBBasis';
import { clampedBasisValues } from './internal/clampedBSpline';
import { eliminate } from './internal/endElimination';
import { totalPositivityOf } from './internal/totalPositivity';
import { checkInteger } from './internal/limits';
import { checkOutputSize } from './budgetChecks';
import { zeros } from './internal/linalg';
import { bsplineDegree } from './masks/bspline';
import { refinableSamples } from './refinable';
import { checkMask, checkSumRule, supportLength } from './support';
import type { BBasisBlocks, CheckedMask, Mask } from './types';
import { MAX_BBASIS_SUPPORT } from './budgets';

export type { BBasisBlock, BBasisBlocks } from './types';

/** The blending B-basis b_0 … b_(n−1) sampled on the grid x of [α, β], and C with b_i = Σ_j C_ij u_j. */
export interface BlendingBBasis {
  readonly x: Float64Array;
  readonly basis: Float64Array[];
  readonly C: Float64Array[];
}

/** Number of start functions u_i = φ(x − i), i = α−L+1 … β−1, on [α, β]: n = β − α + L − 1 (§2, (10)). */
export function bBasisSize(mask: Mask, alpha: number, beta: number): number {
  return basisSize(checkMask(mask), alpha, beta);
}

function basisSize(mask: CheckedMask, alpha: number, beta: number): number {
  checkInterval(alpha, beta);
  return beta - alpha + supportLength(mask) - 1;
}

/**
 * The matrix C of the blending B-basis b = C·u on [α, β] (§3): Carnicer–Peña elimination at both ends,
 * with the infima taken as exact end limits, then scaled so that Σ b_i = 1; for a B-spline φ, the clamped
 * B-spline basis by knot insertion. Costs O(L³) for any n.
 */
export function bBasisBlocks(mask: Mask, alpha: number, beta: number, options: BlocksOptions = {}): BBasisBlocks {
  return checkedBBasisBlocks(checkMask(mask), alpha, beta, options);
}

interface BlocksOptions {
  readonly totallyPositive?: boolean;
}

/** bBasisBlocks of a mask its caller has checked. */
export function checkedBBasisBlocks(mask: CheckedMask, alpha: number, beta: number, options: BlocksOptions = {}): BBasisBlocks {
  const n = basisSize(mask, alpha, beta);
  const L = checkBBasisMask(mask);
  // For a B-spline the B-basis is known in closed form: no end limits, so rounding cannot fake a failed theorem.
  const degree = bsplineDegree(mask);
  if (degree !== null) return clampedBBasisBlocks(degree, n);
  try {
    return eliminate(mask, n, L);
  } catch (error) {
    // Where a theorem proves the start basis TP, a failed sign test is rounding, not a property of φ.
    if (options.totallyPositive && error instanceof RangeError && error.message.startsWith('the start basis')) {
      throw new RangeError(`the blending B-basis cannot be computed accurately for this mask (support L = ${supportLength(mask)}): its end limits drown in rounding.`, { cause: error });
    }
    throw error;
  }
}

/** The n × n matrix C of the blending B-basis on [α, β] (§3), b_i = Σ_j C_ij φ(x − (α−L+1) − j). */
export function bBasisMatrix(given: Mask, alpha: number, beta: number): Float64Array[] {
  const mask = checkMask(given);
  const n = basisSize(mask, alpha, beta);
  checkOutputSize(n * n, `bBasisMatrix on [${alpha}, ${beta}]`);
  return denseMatrix(checkedBBasisBlocks(mask, alpha, beta));
}

/**
 * The blending B-basis on [α, β] (§3) sampled exactly at x = α + i/M^level, with its matrix C
 * over the start basis u_j = φ(x − (α−L+1) − j). For a B-spline φ the samples are the clamped B-spline
 * basis itself (Cox–de Boor), never sums of terms near ±m!.
 */
export function blendingBBasis(given: Mask, alpha: number, beta: number, level: number): BlendingBBasis {
  const mask = checkMask(given);
  const n = basisSize(mask, alpha, beta);
  checkInteger(level, 'level', 0);
  const L = supportLength(mask);
  const grow = mask.dilation ** level;
  const count = (beta - alpha) * grow + 1;
  checkOutputSize(count * (n + 1) + n * n, `blendingBBasis on [${alpha}, ${beta}] at level ${level}`);
  const C = checkedBBasisBlocks(mask, alpha, beta);
  const x = Float64Array.from({ length: count }, (_, g) => alpha + g / grow);
  const degree = bsplineDegree(mask);
  if (degree !== null) return { x, basis: clampedBasisValues(degree, alpha, beta, x), C: denseMatrix(C) };
  const phi = refinableSamples(mask, level).y;
  // u_j(α + g/M^level) = φ((L−1−j) + g/M^level), the entry (L−1−j)·M^level + g of phi.
  const u = (j: number): Float64Array =>
    Float64Array.from({ length: count }, (_, g) => phi[(L - 1 - j) * grow + g] ?? 0);
  const basis = Array.from({ length: n }, (_, j) => u(j));
  // The rows of C are replayed on the values (blockValues), which keeps the digits that C's large entries would cancel.
  for (const block of C.blocks) {
    const rows = block.rows.map(() => new Float64Array(count));
    const values = new Float64Array(block.rows.length);
    for (let g = 0; g < count; g++) {
      blockValues(block, values, (i) => basis[i]![g]!);
      values.forEach((v, r) => (rows[r]![g] = v));
    }
    rows.forEach((row, r) => (basis[block.start + r] = row));
  }
  return { x, basis, C: denseMatrix(C) };
}

/** Cᵀ P for `dim`-vectors P_0 … P_(n−1): the coefficients of Σ P_i b_i in the start basis (§3). */
export function transposeApply({ n, blocks }: BBasisBlocks, points: Float64Array, dim: number): Float64Array {
  if (!Number.isInteger(dim) || dim < 1) throw new RangeError(`dim must be an integer ≥ 1, got ${String(dim)}.`);
  if (!(points instanceof Float64Array)) throw new RangeError('points must be a Float64Array.');
  if (points.length !== n * dim) throw new RangeError(`points must hold ${n} vectors of ${dim} numbers, got length ${points.length}.`);
  const out = Float64Array.from(points);
  for (const { start, rows } of blocks) {
    for (let c = 0; c < rows.length; c++) {
      for (let d = 0; d < dim; d++) {
        let s = 0;
        rows.forEach((row, r) => (s += row[c]! * points[(start + r) * dim + d]!));
        out[(start + c) * dim + d] = s;
      }
    }
  }
  return out;
}

/** The dense n × n form of C. */
export function denseMatrix({ n, blocks }: BBasisBlocks): Float64Array[] {
  const C = zeros(n, n);
  for (let i = 0; i < n; i++) C[i]![i] = 1;
  for (const { start, rows } of blocks) {
    rows.forEach((row, r) => {
      C[start + r]!.fill(0);
      C[start + r]!.set(row, start);
    });
  }
  return C;
}

function checkInterval(alpha: number, beta: number): void {
  if (!Number.isSafeInteger(alpha)) throw new RangeError(`alpha must be an integer, got ${String(alpha)}.`);
  if (!Number.isSafeInteger(beta)) throw new RangeError(`beta must be an integer, got ${String(beta)}.`);
  if (!(alpha < beta)) throw new RangeError(`alpha and beta must satisfy alpha < beta, got alpha = ${alpha}, beta = ${beta}.`);
}

function checkBBasisMask(mask: CheckedMask): number {
  checkSumRule(mask);
  if ((mask.coefficients.length - 1) % (mask.dilation - 1) !== 0) {
    throw new RangeError('mask: its support K/(M−1) is not a whole number of steps, so the blending B-basis of §3 does not apply.');
  }
  // A family's masks (their constructor knows their symbol) are tested by the elimination itself; a bare mask must bring a theorem.
  if (mask.known?.factors === undefined) {
    const { proven, reason } = totalPositivityOf(mask);
    if (!proven) throw new RangeError(`mask: the blending B-basis needs a totally positive φ, and ${reason.charAt(0).toLowerCase()}${reason.slice(1)}`);
  }
  const L = supportLength(mask);
  const a = mask.coefficients;
  if (L > MAX_BBASIS_SUPPORT) throw new RangeError(`mask support L must be at most ${MAX_BBASIS_SUPPORT} for the B-basis, got ${L}.`);
  if (a[0] === 0 || a[a.length - 1] === 0) {
    throw new RangeError('mask end coefficients a_0 and a_K must be nonzero for the B-basis: otherwise a start function vanishes on [α, β].');
  }
  return L;
}
