import { solve, zeros, type Matrix } from './linalg';
import { nonzeroRange } from './polynomial';
import { SUM_RULE_TOLERANCE, supportLength } from './maskShape';
import type { CheckedMask } from './types';

/**
 * φ(0), …, φ(L) of a checked mask that satisfies the sum rule, with L within MAX_INTEGER_SUPPORT (integerValues
 * checks both): the eigenvector of T[i][j] = a_(Mi−j) for eigenvalue 1 whose entries add to 1 (docs/math.md).
 * When that eigenvalue is not simple (the box, a shifted box: φ has jumps at integers), the values are the
 * averages (φ(t−) + φ(t+))/2 of the one-sided limits, which satisfy the refinement equation as well.
 */
export function integerValuesOf(mask: CheckedMask): Float64Array {
  const L = supportLength(mask);
  const M = mask.dilation;
  // Zeros at the ends only shift φ (by a whole step when the leading ones are a multiple of M − 1) or pad it:
  // the values come from the mask without them, so that zero padding cannot make the eigenvalue 1 multiple.
  const { low, high } = nonzeroRange(mask.coefficients);
  const shift = low % (M - 1) === 0 ? low / (M - 1) : 0;
  const a = mask.coefficients.subarray(shift * (M - 1), high + 1);
  const size = Math.max(1, Math.ceil((a.length - 1) / (M - 1)));
  const T = (i: number, j: number) => a[M * i - j] ?? 0;
  const values = clean(eigenvectorOfOne(T, size + 1) ?? midpointValues(a, M, size) ?? symmetricSolution(T, a, size), a, M);
  const out = new Float64Array(L + 1);
  out.set(values, shift);
  return out;
}

/** The solution of T v = v with Σ v = 1 for the n × n matrix T(i, j) whose columns sum to 1, or null if it is not unique. */
function eigenvectorOfOne(T: (i: number, j: number) => number, n: number): Float64Array | null {
  // The rows of T − I add to zero (the sum rule), so one of them can give way to Σ v = 1.
  const system: Matrix = zeros(n, n);
  for (let i = 0; i < n - 1; i++) for (let j = 0; j < n; j++) system[i]![j] = T(i, j) - (i === j ? 1 : 0);
  system[n - 1]!.fill(1);
  const rhs = new Float64Array(n);
  rhs[n - 1] = 1;
  const v = solve(system, rhs);
  if (!v) return null;
  // The row given way must hold too: it does when every column of T sums to 1.
  let residual = 0;
  let scale = 0;
  for (let i = 0; i < n; i++) {
    let s = -v[i]!;
    for (let j = 0; j < n; j++) s += T(i, j) * v[j]!;
    residual = Math.max(residual, Math.abs(s));
    scale = Math.max(scale, Math.abs(v[i]!));
  }
  return residual <= 1e-9 * Math.max(1, scale) ? v : null;
}

/**
 * (φ(t−) + φ(t+))/2 for t = 0 … L. Near an integer, w(y) = (φ(y+s))_(s=0..L−1) satisfies w(y/M) = T0 w(y) and
 * w(1 − (1−y)/M) = T_(M−1) w(1−y), T_e[i][j] = a_(Mi+e−j): φ(s+) is the fixed point of T0, φ(s+1−) that of T_(M−1).
 */
function midpointValues(a: Float64Array, M: number, L: number): Float64Array | null {
  const right = eigenvectorOfOne((i, j) => a[M * i - j] ?? 0, L);
  const left = eigenvectorOfOne((i, j) => a[M * i + M - 1 - j] ?? 0, L);
  if (!right || !left) return null;
  return Float64Array.from({ length: L + 1 }, (_, t) => ((left[t - 1] ?? 0) + (right[t] ?? 0)) / 2);
}

/**
 * For a symmetric mask whose eigenvalue 1 is numerically multiple (an end coefficient within rounding of 0):
 * the least-squares solution of (T − I) v = 0, Σ v = 1, v_t = v_(L−t).
 */
function symmetricSolution(T: (i: number, j: number) => number, a: Float64Array, L: number): Float64Array {
  const size = L + 1;
  if (!isSymmetric(a)) throw new RangeError('mask: the refinement equation does not determine φ at the integers for this mask.');
  const rows: Float64Array[] = Array.from({ length: size }, (_, i) => Float64Array.from({ length: size }, (_, j) => T(i, j) - (i === j ? 1 : 0)));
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
  if (!v) throw new RangeError('mask: the refinement equation does not determine φ at the integers for this mask.');
  return v;
}

/** Removes rounding that the exact values cannot have: φ(0) = a_0 φ(0) forces φ(0) = 0 unless a_0 = 1, and likewise at L. */
function clean(v: Float64Array, a: Float64Array, M: number): Float64Array {
  const L = v.length - 1;
  if (a.length - 1 === (M - 1) * L && isSymmetric(a)) {
    for (let t = 0; t < L - t; t++) v[t] = v[L - t] = (v[t]! + v[L - t]!) / 2;
  }
  // Within the sum rule's tolerance of 1, a_0 (or a_K) is read as 1, as the sum rule itself reads it.
  if (Math.abs(a[0]! - 1) > SUM_RULE_TOLERANCE) v[0] = 0;
  if (Math.abs((a[(M - 1) * L] ?? 0) - 1) > SUM_RULE_TOLERANCE) v[L] = 0;
  let sum = 0;
  for (const value of v) sum += value;
  return v.map((value) => value / sum);
}

/** Central symmetry a_k = a_(K−k) with a_K at (M−1)L, so that φ(t) = φ(L − t). */
function isSymmetric(a: Float64Array): boolean {
  const K = a.length - 1;
  for (let k = 0; k <= K; k++) if (Math.abs(a[k]! - a[K - k]!) > 1e-13) return false;
  return true;
}
