/**
 * Solves G X = B for a symmetric positive definite n × n matrix G (row-major) and `rhs.length` right-hand
 * sides, by Cholesky; G and the right-hand sides are overwritten. Throws a RangeError when G is not positive definite.
 */
export function choleskySolve(G: Float64Array, n: number, rhs: readonly Float64Array[]): void {
  for (let j = 0; j < n; j++) {
    let d = G[j * n + j]!;
    for (let k = 0; k < j; k++) d -= G[j * n + k]! ** 2;
    if (!(d > 0)) throw new RangeError('the least-squares system is singular: use fewer control points or a longer curve.');
    const root = Math.sqrt(d);
    G[j * n + j] = root;
    for (let i = j + 1; i < n; i++) {
      let s = G[i * n + j]!;
      for (let k = 0; k < j; k++) s -= G[i * n + k]! * G[j * n + k]!;
      G[i * n + j] = s / root;
    }
  }
  for (const b of rhs) {
    for (let i = 0; i < n; i++) {
      let s = b[i]!;
      for (let k = 0; k < i; k++) s -= G[i * n + k]! * b[k]!;
      b[i] = s / G[i * n + i]!;
    }
    for (let i = n - 1; i >= 0; i--) {
      let s = b[i]!;
      for (let k = i + 1; k < n; k++) s -= G[k * n + i]! * b[k]!;
      b[i] = s / G[i * n + i]!;
    }
  }
}
