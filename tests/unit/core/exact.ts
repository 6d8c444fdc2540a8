/**
 * Exact rational reference computations for the core tests, written from the papers' formulas and
 * independent of src/: BigInt fractions, the masks (13), (15), (16), (25), (16 of the second paper),
 * φ at the integers by exact Gaussian elimination, and φ at i/M^J by the refinement equation (18).
 */

/** A fraction n/d in lowest terms with d > 0. */
export interface Q {
  readonly n: bigint;
  readonly d: bigint;
}

function gcd(a: bigint, b: bigint): bigint {
  a = a < 0n ? -a : a;
  b = b < 0n ? -b : b;
  while (b !== 0n) [a, b] = [b, a % b];
  return a;
}

export function q(n: bigint | number, d: bigint | number = 1n): Q {
  let nn = BigInt(n);
  let dd = BigInt(d);
  if (dd === 0n) throw new Error('zero denominator');
  if (dd < 0n) [nn, dd] = [-nn, -dd];
  const g = gcd(nn, dd) || 1n;
  return { n: nn / g, d: dd / g };
}

export const ZERO = q(0);
export const ONE = q(1);
export const add = (a: Q, b: Q): Q => q(a.n * b.d + b.n * a.d, a.d * b.d);
export const sub = (a: Q, b: Q): Q => q(a.n * b.d - b.n * a.d, a.d * b.d);
export const mul = (a: Q, b: Q): Q => q(a.n * b.n, a.d * b.d);
export const div = (a: Q, b: Q): Q => q(a.n * b.d, a.d * b.n);
export const sum = (xs: readonly Q[]): Q => xs.reduce(add, ZERO);

/** The double nearest to the fraction (to within one unit in the last place). */
export function toNumber(x: Q): number {
  if (x.n === 0n) return 0;
  const sign = x.n < 0n ? -1 : 1;
  const n = x.n < 0n ? -x.n : x.n;
  const shift = BigInt(Math.max(0, x.d.toString(2).length - n.toString(2).length + 80));
  return (sign * Number((n << shift) / x.d)) / 2 ** Number(shift);
}

export function binom(n: number, k: number): bigint {
  if (k < 0 || k > n) return 0n;
  let c = 1n;
  for (let i = 1; i <= k; i++) c = (c * BigInt(n - k + i)) / BigInt(i);
  return c;
}

export function factorial(n: number): bigint {
  let f = 1n;
  for (let i = 2; i <= n; i++) f *= BigInt(i);
  return f;
}

/** Coefficients of (1 + z + … + z^(M−1))^(N+1), by repeated multiplication. */
export function boxPower(N: number, M: number): bigint[] {
  let c = [1n];
  for (let p = 0; p <= N; p++) {
    const next = new Array<bigint>(c.length + M - 1).fill(0n);
    c.forEach((ci, i) => {
      for (let j = 0; j < M; j++) next[i + j]! += ci;
    });
    c = next;
  }
  return c;
}

/** The B-spline mask (13), M^−N (1 + … + z^(M−1))^(N+1). */
export function bsplineExact(N: number, M: number): Q[] {
  const scale = BigInt(M) ** BigInt(N);
  return boxPower(N, M).map((c) => q(c, scale));
}

/** The Pitolli mask (25): a_k = h b_{k,N,M} + (1 − h) b_{k−1,M+N−4,M}. */
export function pitolliExact(h: Q, N: number, M: number): Q[] {
  const high = bsplineExact(N, M);
  const low = bsplineExact(M + N - 4, M);
  return high.map((b, k) => add(mul(h, b), mul(sub(ONE, h), low[k - 1] ?? ZERO)));
}

/** The GPP (m, h) mask (16) of the second paper for an integer h: 2^−h [C(m+1,j) + 4(2^(h−m) − 1) C(m−1,j−1)]. */
export function gppExact(m: number, h: number): Q[] {
  const twoPow = (e: number): Q => (e >= 0 ? q(2n ** BigInt(e)) : q(1n, 2n ** BigInt(-e)));
  const perturbation = mul(q(4), sub(twoPow(h - m), ONE));
  return Array.from({ length: m + 2 }, (_, j) => mul(twoPow(-h), add(q(binom(m + 1, j)), mul(perturbation, q(binom(m - 1, j - 1))))));
}

/** φ(0), …, φ(L): (T − I) v = 0 with T[i][j] = a_(Mi−j), one row replaced by Σ v = 1, by exact elimination. */
export function integerValuesExact(a: readonly Q[], M: number): Q[] {
  const L = (a.length - 1) / (M - 1);
  const size = L + 1;
  const rows = Array.from({ length: size }, (_, i) => [
    ...Array.from({ length: size }, (_, j) => sub(a[M * i - j] ?? ZERO, i === j ? ONE : ZERO)),
    ZERO,
  ]);
  rows[L] = [...new Array<Q>(size).fill(ONE), ONE];
  for (let c = 0; c < size; c++) {
    const p = rows.findIndex((row, r) => r >= c && row[c]!.n !== 0n);
    if (p < 0) throw new Error('singular');
    [rows[c], rows[p]] = [rows[p]!, rows[c]!];
    for (let r = 0; r < size; r++) {
      if (r === c || rows[r]![c]!.n === 0n) continue;
      const f = div(rows[r]![c]!, rows[c]![c]!);
      rows[r] = rows[r]!.map((v, k) => sub(v, mul(f, rows[c]![k]!)));
    }
  }
  return rows.map((row, i) => div(row[size]!, row[i]!));
}

/** φ(i / M^J) for i = 0 … L·M^J, from the integer values and the refinement equation φ(x) = Σ a_k φ(Mx − k). */
export function phiExact(a: readonly Q[], M: number, J: number): Q[] {
  const L = (a.length - 1) / (M - 1);
  let values = integerValuesExact(a, M);
  for (let j = 1; j <= J; j++) {
    const coarse = M ** (j - 1);
    const previous = values;
    values = Array.from({ length: L * M ** j + 1 }, (_, i) =>
      sum(a.map((ak, k) => mul(ak, previous[i - k * coarse] ?? ZERO))),
    );
  }
  return values;
}

/** The cardinal B-spline B_N(x) on [0, N+1] by the truncated-power formula (1/N!) Σ_j (−1)^j C(N+1,j) (x−j)_+^N. */
export function bsplineValue(N: number, x: Q): Q {
  let s = ZERO;
  for (let j = 0; j <= N + 1; j++) {
    const t = sub(x, q(j));
    if (t.n <= 0n) continue;
    const power = q(t.n ** BigInt(N), t.d ** BigInt(N));
    const term = mul(q(binom(N + 1, j)), power);
    s = j % 2 === 0 ? add(s, term) : sub(s, term);
  }
  return div(s, q(factorial(N)));
}

/** Points of the closed curve γ(i/M^J) = Σ_k P_(k mod n) φ(i/M^J − k), i = 0 … n·M^J − 1, from exact φ samples. */
export function closedCurveExact(points: readonly (readonly [Q, Q])[], phi: readonly Q[], M: number, J: number): [Q, Q][] {
  const n = points.length;
  const grid = M ** J;
  const span = phi.length - 1;
  return Array.from({ length: n * grid }, (_, i) => {
    let x = ZERO;
    let y = ZERO;
    for (let k = Math.floor((i - span) / grid); k * grid <= i; k++) {
      const w = phi[i - k * grid];
      if (!w || w.n === 0n) continue;
      const p = points[((k % n) + n) % n]!;
      x = add(x, mul(w, p[0]));
      y = add(y, mul(w, p[1]));
    }
    return [x, y];
  });
}
