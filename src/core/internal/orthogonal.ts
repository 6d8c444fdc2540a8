import type { Matrix } from './linalg';

// The orthogonal transforms that the real Schur form (eigen.ts) is built from: Householder reflections and plane rotations.

/** The Householder reflection I − 2uuᵀ/uᵀu, with u zero before index `from` and uu = uᵀu. */
export interface Reflection {
  readonly u: Float64Array;
  readonly from: number;
  readonly uu: number;
}

/** M ← (I − 2uuᵀ/uᵀu) M on rows from..n−1, columns col0..n−1. */
export function reflectRows(M: Matrix, { u, from, uu }: Reflection, col0: number): void {
  const n = u.length;
  for (let j = col0; j < M[0]!.length; j++) {
    let s = 0;
    for (let r = from; r < n; r++) s += u[r]! * M[r]![j]!;
    const f = (2 * s) / uu;
    for (let r = from; r < n; r++) M[r]![j]! -= f * u[r]!;
  }
}

/** M ← M (I − 2uuᵀ/uᵀu), acting on columns from..n−1. */
export function reflectColumns(M: Matrix, { u, from, uu }: Reflection): void {
  const n = u.length;
  for (const row of M) {
    let s = 0;
    for (let c = from; c < n; c++) s += row[c]! * u[c]!;
    const f = (2 * s) / uu;
    for (let c = from; c < n; c++) row[c]! -= f * u[c]!;
  }
}

/** Plane rotation G acting on indices (k, k+1): Gᵀ·(a, b) = (r, 0). */
export interface Rotation {
  readonly k: number;
  readonly c: number;
  readonly s: number;
}

export function rotation(k: number, a: number, b: number): Rotation {
  const r = Math.hypot(a, b);
  return r === 0 ? { k, c: 1, s: 0 } : { k, c: a / r, s: b / r };
}

export function rotateRows(M: Matrix, { k, c, s }: Rotation, col0: number): void {
  const top = M[k]!;
  const bottom = M[k + 1]!;
  for (let j = col0; j < top.length; j++) {
    const x = top[j]!;
    const y = bottom[j]!;
    top[j] = c * x + s * y;
    bottom[j] = -s * x + c * y;
  }
}

export function rotateColumns(M: Matrix, { k, c, s }: Rotation, rowEnd: number): void {
  for (let i = 0; i < rowEnd; i++) {
    const row = M[i]!;
    const x = row[k]!;
    const y = row[k + 1]!;
    row[k] = c * x + s * y;
    row[k + 1] = -s * x + c * y;
  }
}
