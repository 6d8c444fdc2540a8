import { MAX_JOB_GRID_POINTS, MAX_LEVEL } from '../../core/budgets';
import { type Scheme, makeMask } from '../../schemes/index';
import { bBasisTheorem, type BlendingBBasis, blendingBBasis, type PropositionA, propositionA, refinableValues, supportLength } from '../../core/index';

export { propositionA, type PropositionA };

export interface BBasisInput {
  readonly scheme: Scheme;
  readonly alpha: number;
  readonly beta: number;
}

/** The core's blending B-basis b_0 … b_(n−1) on its grid x (without C), beside the shifted φ, with its checks. */
export interface BBasisOutput extends Omit<BlendingBBasis, 'C'> {
  readonly n: number;
  readonly L: number;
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

/** The blending B-basis of a scheme's φ on [α, β] (second paper, §3), beside the shifted φ, with its checks. */
export function bbasis(input: BBasisInput): BBasisOutput {
  const { alpha, beta } = input;
  const mask = makeMask(input.scheme);
  const L = supportLength(mask);
  const M = mask.dilation;
  const level = Math.max(0, Math.min(MAX_LEVEL, Math.floor(Math.log(MAX_JOB_GRID_POINTS / (beta - alpha)) / Math.log(M))));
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
  return { n, L, x, basis, shifted, partitionError, endPointError, minimum, propositionA: propositionA(mask, basis, C, bBasisTheorem(mask)) };
}
