/** Dense matrices as arrays of rows. */
export type Matrix = Float64Array[];

/** A rows × cols matrix of zeros. */
export function zeros(rows: number, cols: number): Matrix {
  return Array.from({ length: rows }, () => new Float64Array(cols));
}

/**
 * Solves A x = b by Gaussian elimination with partial pivoting (A square, not modified).
 * Returns null when a pivot falls below `tolerance` times the largest entry: A is singular.
 */
export function solve(A: Matrix, b: Float64Array, tolerance = 1e-12): Float64Array | null {
  const n = b.length;
  const m = A.map((row) => Float64Array.from(row));
  const x = Float64Array.from(b);
  let scale = 0;
  for (const row of m) for (const v of row) scale = Math.max(scale, Math.abs(v));
  for (let c = 0; c < n; c++) {
    let p = c;
    for (let r = c + 1; r < n; r++) if (Math.abs(m[r]![c]!) > Math.abs(m[p]![c]!)) p = r;
    if (!(Math.abs(m[p]![c]!) > tolerance * scale)) return null;
    [m[c], m[p]] = [m[p]!, m[c]!];
    [x[c], x[p]] = [x[p]!, x[c]!];
    const pivotRow = m[c]!;
    for (let r = c + 1; r < n; r++) {
      const row = m[r]!;
      const f = row[c]! / pivotRow[c]!;
      if (f === 0) continue;
      for (let k = c; k < n; k++) row[k]! -= f * pivotRow[k]!;
      x[r]! -= f * x[c]!;
    }
  }
  for (let r = n - 1; r >= 0; r--) {
    const row = m[r]!;
    let s = x[r]!;
    for (let k = r + 1; k < n; k++) s -= row[k]! * x[k]!;
    x[r] = s / row[r]!;
  }
  return x;
}
