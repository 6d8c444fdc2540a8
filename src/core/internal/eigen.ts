import type { Matrix } from './linalg';
import { reflectColumns, reflectRows, rotateColumns, rotateRows, rotation, type Rotation } from './orthogonal';

/** An eigenvalue λ and a unit eigenvector e with A e = λ e. */
export interface EigenPair {
  readonly value: number;
  readonly vector: Float64Array;
}

const MAX_SIZE = 64;
const EPS = Number.EPSILON;

/** A = Q T Qᵀ with Q orthogonal and T upper triangular, its diagonal (the eigenvalues) ordered by |λ| descending. */
export interface RealSchur {
  readonly T: Matrix;
  readonly Q: Matrix;
}

/**
 * The real Schur form of a small real matrix whose eigenvalues are all real, ordered by |λ| descending:
 * Householder reduction to Hessenberg form, shifted QR, then swaps of neighbouring eigenvalues.
 * Column k of Q spans, with columns 0 … k−1, the invariant subspace of the k+1 largest eigenvalues.
 * Throws a RangeError when the matrix has complex eigenvalues.
 */
export function realSchur(A: Matrix): RealSchur {
  const { T, Q, exponent } = scaledSchur(A);
  return { T: T.map((row) => row.map((v) => timesPowerOfTwo(v, -exponent))), Q };
}

/**
 * The eigenpairs of a small real matrix whose eigenvalues are all real, sorted by |λ| descending:
 * the ordered Schur form, then back substitution. Throws a RangeError when the matrix has complex eigenvalues.
 */
export function realEigenpairs(A: Matrix): EigenPair[] {
  const { T, Q, exponent } = scaledSchur(A);
  return T.map((row, k) => ({ value: timesPowerOfTwo(row[k]!, -exponent), vector: schurEigenvector(T, Q, k) }));
}

/** The ordered Schur form of A·2^exponent, the power of two chosen so that the largest entry is near 1. */
function scaledSchur(A: Matrix): RealSchur & { readonly exponent: number } {
  if (!Array.isArray(A)) throw new RangeError('A must be an array of rows (Float64Array or number[]).');
  const n = A.length;
  if (n < 1 || n > MAX_SIZE) throw new RangeError(`A must be a square matrix of size 1 to ${MAX_SIZE}, got ${n} rows.`);
  let largest = 0;
  for (const row of A) {
    if (row === null || typeof row !== 'object' || row.length !== n) throw new RangeError(`A must be square: a row has ${String(row?.length)} entries, not ${n}.`);
    for (const v of row) {
      if (!Number.isFinite(v)) throw new RangeError(`A must have finite entries, got ${v}.`);
      largest = Math.max(largest, Math.abs(v));
    }
  }
  // Scaling by a power of two is exact and keeps every tolerance below away from underflow.
  const exponent = largest === 0 ? 0 : -Math.round(Math.log2(largest));
  const T = A.map((row) => row.map((v) => timesPowerOfTwo(v, exponent)));
  const Q = identity(n);
  toHessenberg(T, Q);
  toSchur(T, Q);
  orderByModulus(T, Q);
  return { T, Q, exponent };
}

/** Bubble-sorts the diagonal of the triangular T by |λ| descending, swapping neighbours by rotations. */
function orderByModulus(T: Matrix, Q: Matrix): void {
  const n = T.length;
  for (let pass = 0; pass < n; pass++) {
    for (let k = 0; k + 1 < n - pass; k++) {
      const a = T[k]![k]!;
      const c = T[k + 1]![k + 1]!;
      if (!(Math.abs(c) > Math.abs(a))) continue;
      // (b, c − a) is the eigenvector of the 2×2 block for c; rotating it onto the first axis swaps a and c.
      const g = rotation(k, T[k]![k + 1]!, c - a);
      rotateRows(T, g, k + 2);
      rotateColumns(T, g, k);
      rotateColumns(Q, g, Q.length);
      T[k]![k] = c;
      T[k + 1]![k + 1] = a;
      T[k + 1]![k] = 0;
    }
  }
}

/** v·2^e without overflow of 2^e itself (|e| ≤ 2100). */
function timesPowerOfTwo(v: number, e: number): number {
  const half = Math.trunc(e / 2);
  return v * 2 ** half * 2 ** (e - half);
}

function identity(n: number): Matrix {
  return Array.from({ length: n }, (_, i) => {
    const row = new Float64Array(n);
    row[i] = 1;
    return row;
  });
}

/** H ← Pᵀ H P with Householder reflections P so that H is upper Hessenberg; Q ← Q P. */
function toHessenberg(H: Matrix, Q: Matrix): void {
  const n = H.length;
  for (let c = 0; c < n - 2; c++) {
    let norm = 0;
    for (let r = c + 1; r < n; r++) norm = Math.hypot(norm, H[r]![c]!);
    if (norm === 0) continue;
    // u is built from the column divided by its norm, so that uᵀu cannot underflow.
    const u = new Float64Array(n);
    const head = H[c + 1]![c]! / norm;
    for (let r = c + 1; r < n; r++) u[r] = H[r]![c]! / norm;
    u[c + 1] = head + (head > 0 ? 1 : -1);
    let uu = 0;
    for (let r = c + 1; r < n; r++) uu += u[r]! * u[r]!;
    if (uu === 0) continue;
    const reflection = { u, from: c + 1, uu };
    reflectRows(H, reflection, 0);
    reflectColumns(H, reflection);
    reflectColumns(Q, reflection);
    for (let r = c + 2; r < n; r++) H[r]![c] = 0;
  }
}

/**
 * Eigenvalues of the 2×2 block [[a, b], [c, d]] of H at (k, k), or null when they are complex. An imaginary part
 * below `tiny` (or 1e-8 of the block's scale) is rounding around a double real root, so it is read as zero; so is
 * one below 4√(tiny·scale), the size by which rounding of order `tiny` splits a double root with a Jordan block.
 */
function eigenvalues2(H: Matrix, k: number, tiny: number): [number, number] | null {
  const a = H[k]![k]!;
  const b = H[k]![k + 1]!;
  const c = H[k + 1]![k]!;
  const d = H[k + 1]![k + 1]!;
  const half = (a - d) / 2;
  const mean = (a + d) / 2;
  const disc = half * half + b * c;
  const imaginary = Math.sqrt(Math.max(0, -disc));
  const scale = Math.abs(a) + Math.abs(d);
  if (disc < 0 && imaginary > tiny && imaginary > 1e-8 * scale && imaginary > 4 * Math.sqrt(tiny * scale)) return null;
  const root = Math.sqrt(Math.max(0, disc));
  // Adding the root with the mean's sign avoids cancellation; the other root comes from the determinant.
  const big = mean + (mean >= 0 ? root : -root);
  const small = big === 0 ? 0 : (a * d - b * c) / big;
  return [big, small];
}

const complexError = () =>
  new RangeError('the matrix has complex eigenvalues, or its QR iteration did not converge to real ones.');

/**
 * Shifted QR on the Hessenberg H until it is upper triangular (real Schur form), accumulating Q.
 * Rotations act on whole rows and columns, so that H stays similar to A through Q.
 */
function toSchur(H: Matrix, Q: Matrix): void {
  const n = H.length;
  let norm = 0;
  for (const row of H) for (const v of row) norm = Math.max(norm, Math.abs(v));
  // Below this a subdiagonal entry is negligible even beside the smallest eigenvalues we need.
  const floor = EPS * EPS * norm;
  let hi = n - 1;
  let iterations = 0;
  let sinceDeflation = 0;
  while (hi > 0) {
    let lo = hi;
    while (lo > 0) {
      const scale = Math.abs(H[lo - 1]![lo - 1]!) + Math.abs(H[lo]![lo]!);
      if (Math.abs(H[lo]![lo - 1]!) <= Math.max(EPS * scale, floor)) {
        H[lo]![lo - 1] = 0;
        break;
      }
      lo--;
    }
    if (lo === hi) {
      hi--;
      sinceDeflation = 0;
      continue;
    }
    const c = H[hi]![hi - 1]!;
    const d = H[hi]![hi]!;
    const pair = eigenvalues2(H, hi - 1, EPS * norm);
    if (lo === hi - 1) {
      if (!pair) throw complexError();
      splitBlock(H, Q, hi - 1, pair[0]);
      hi -= 2;
      sinceDeflation = 0;
      continue;
    }
    if (++iterations > 100 * n) throw complexError();
    sinceDeflation++;
    let shift = pair ? (Math.abs(pair[0] - d) < Math.abs(pair[1] - d) ? pair[0] : pair[1]) : d;
    // A real shift cannot converge to a complex pair; an occasional exceptional shift breaks cycles.
    if (sinceDeflation % 11 === 0) shift = d + 1.5 * Math.abs(c);
    qrStep(H, Q, { lo, hi, shift });
  }
}

/** The rows and columns lo..hi that one QR step acts on, and its shift μ. */
interface ShiftedWindow {
  readonly lo: number;
  readonly hi: number;
  readonly shift: number;
}

/** One explicitly shifted QR step H − μI = QR, H ← RQ + μI on the window lo..hi. */
function qrStep(H: Matrix, Q: Matrix, { lo, hi, shift }: ShiftedWindow): void {
  for (let i = lo; i <= hi; i++) H[i]![i]! -= shift;
  const rotations: Rotation[] = [];
  for (let k = lo; k < hi; k++) {
    const g = rotation(k, H[k]![k]!, H[k + 1]![k]!);
    rotateRows(H, g, k);
    H[k + 1]![k] = 0;
    rotations.push(g);
  }
  for (const g of rotations) {
    rotateColumns(H, g, g.k + 2);
    rotateColumns(Q, g, Q.length);
  }
  for (let i = lo; i <= hi; i++) H[i]![i]! += shift;
}

/** Makes the 2×2 block at (k, k) upper triangular with its real eigenvalue λ first. */
function splitBlock(H: Matrix, Q: Matrix, k: number, lambda: number): void {
  // (x, y) is an eigenvector of the block; rotating it onto the first axis zeroes the subdiagonal.
  const a = H[k]![k]! - lambda;
  const b = H[k]![k + 1]!;
  const c = H[k + 1]![k]!;
  const d = H[k + 1]![k + 1]! - lambda;
  const [x, y] = Math.abs(a) + Math.abs(b) >= Math.abs(c) + Math.abs(d) ? [-b, a] : [-d, c];
  const g = rotation(k, x, y);
  rotateRows(H, g, k);
  rotateColumns(H, g, k + 2);
  rotateColumns(Q, g, Q.length);
  H[k + 1]![k] = 0;
}

/** The unit eigenvector Q x for λ = T[k][k], where T x = λ x is solved upwards with x_k = 1. */
function schurEigenvector(T: Matrix, Q: Matrix, k: number): Float64Array {
  const n = T.length;
  const lambda = T[k]![k]!;
  let norm = 0;
  for (const row of T) for (const v of row) norm = Math.max(norm, Math.abs(v));
  const tiny = EPS * (norm === 0 ? 1 : norm);
  const x = new Float64Array(n);
  x[k] = 1;
  for (let i = k - 1; i >= 0; i--) {
    let s = 0;
    for (let j = i + 1; j <= k; j++) s += T[i]![j]! * x[j]!;
    const gap = T[i]![i]! - lambda;
    // A repeated eigenvalue makes the gap vanish; perturbing it by rounding keeps x finite.
    x[i] = -s / (Math.abs(gap) < tiny ? tiny : gap);
  }
  const e = new Float64Array(n);
  for (let r = 0; r < n; r++) {
    let s = 0;
    for (let j = 0; j <= k; j++) s += Q[r]![j]! * x[j]!;
    e[r] = s;
  }
  let length = 0;
  let largest = 0;
  for (const v of e) {
    length = Math.hypot(length, v);
    if (Math.abs(v) > Math.abs(largest)) largest = v;
  }
  const sign = largest < 0 ? -1 : 1;
  return e.map((v) => (sign * v) / length);
}
