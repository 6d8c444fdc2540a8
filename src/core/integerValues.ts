import { solve, zeros, type Matrix } from './internal/linalg';
import { checkSumRule, isSymmetric, supportLength } from './support';
import type { Mask } from './types';

/**
 * φ(0), …, φ(L): the eigenvector of T[i][j] = a_(Mi−j) for eigenvalue 1 whose entries add to 1 (docs/math.md).
 * When that eigenvalue is not simple (the box, or a shifted box), the symmetric eigenvector is taken:
 * it averages the one-sided limits at the jumps.
 */
export function integerValues(mask: Mask): Float64Array {
  checkSumRule(mask);
  const L = supportLength(mask);
  const a = mask.coefficients;
  const M = mask.dilation;
  const size = L + 1;
  const T: Matrix = zeros(size, size);
  for (let i = 0; i < size; i++) {
    for (let j = 0; j < size; j++) T[i]![j] = (a[M * i - j] ?? 0) - (i === j ? 1 : 0);
  }
  // The rows of T − I add to zero (the sum rule), so one of them can give way to Σ φ(t) = 1.
  const system = T.map((row) => Float64Array.from(row));
  system[L] = new Float64Array(size).fill(1);
  const rhs = new Float64Array(size);
  rhs[L] = 1;
  const symmetric = isSymmetric(mask);
  const simple = solve(system, rhs);
  if (!simple && !symmetric) {
    throw new RangeError('the refinement equation has no unique solution at the integers for this non-symmetric mask.');
  }
  return clean(simple ?? symmetricSolution(T, L), mask, symmetric);
}

/** Removes rounding that the exact values cannot have: φ(0) = a_0 φ(0) forces φ(0) = 0 unless a_0 = 1. */
function clean(v: Float64Array, mask: Mask, symmetric: boolean): Float64Array {
  const a = mask.coefficients;
  const L = v.length - 1;
  if (symmetric) {
    for (let t = 0; t < L - t; t++) v[t] = v[L - t] = (v[t]! + v[L - t]!) / 2;
  }
  if (a[0] !== 1) v[0] = 0;
  if (a[a.length - 1] !== 1) v[L] = 0;
  let sum = 0;
  for (const value of v) sum += value;
  return v.map((value) => value / sum);
}

function symmetricSolution(TminusI: Matrix, L: number): Float64Array {
  const size = L + 1;
  const rows: Matrix = [...TminusI];
  const rhs: number[] = new Array<number>(size).fill(0);
  rows.push(new Float64Array(size).fill(1));
  rhs.push(1);
  for (let t = 0; t < size - 1 - t; t++) {
    const row = new Float64Array(size);
    row[t] = 1;
    row[L - t] = -1;
    rows.push(row);
    rhs.push(0);
  }
  const normal = zeros(size, size);
  const right = new Float64Array(size);
  rows.forEach((row, r) => {
    for (let i = 0; i < size; i++) {
      right[i]! += row[i]! * rhs[r]!;
      for (let j = 0; j < size; j++) normal[i]![j]! += row[i]! * row[j]!;
    }
  });
  const v = solve(normal, right);
  if (!v) throw new RangeError('the refinement equation has no symmetric solution at the integers for this mask.');
  return v;
}
