import { MAX_WORK } from '../budgets';
import { checkInteger } from '../internal/limits';
import { checkOutputSize } from '../budgetChecks';
import type { Mask } from '../types';

// Exact big-integer powers cost O(N²M²); past this the float recurrence is used.
const EXACT_LIMIT = 4096;

/** The coefficients of (1 + z + … + z^(M−1))^(N+1), exactly, as big integers. */
export function boxPowerCoefficients(N: number, M: number): bigint[] {
  let c: bigint[] = [1n];
  for (let p = 0; p <= N; p++) {
    const next = new Array<bigint>(c.length + M - 1).fill(0n);
    for (let i = 0; i < c.length; i++) {
      const ci = c[i]!;
      for (let j = 0; j < M; j++) next[i + j]! += ci;
    }
    c = next;
  }
  return c;
}

/** Nearest double to the rational p / q (q > 0). */
export function ratio(p: bigint, q: bigint): number {
  const shift = Math.max(0, q.toString(2).length - p.toString(2).length + 64);
  return Number((p << BigInt(shift)) / q) / 2 ** shift;
}

function boxPowerFloat(N: number, M: number): Float64Array {
  let c = new Float64Array([M]);
  for (let p = 0; p <= N; p++) {
    const next = new Float64Array(c.length + M - 1);
    for (let i = 0; i < c.length; i++) {
      const ci = c[i]! / M;
      for (let j = 0; j < M; j++) next[i + j]! += ci;
    }
    c = next;
  }
  return c;
}

// The masks made last, by "N M": Pitolli's and the GPP masks are made of B-spline masks, and a slider on h
// asks for the same two again at every step. Each caller gets its own copy.
const recent = new Map<string, Float64Array>();
const RECENT = 16;

/** B-spline mask (13): Σ b_k z^k = M^−N (1 + z + … + z^(M−1))^(N+1), for any N ≥ 0 and M ≥ 2. */
export function bsplineMask(N: number, M: number): Mask {
  const key = `${N} ${M}`;
  let coefficients = recent.get(key);
  if (coefficients === undefined) {
    coefficients = bsplineCoefficients(N, M);
    if (recent.size >= RECENT) recent.delete(recent.keys().next().value!);
    recent.set(key, coefficients);
  }
  return { coefficients: coefficients.slice(), dilation: M, known: { factors: N + 1 } };
}

function bsplineCoefficients(N: number, M: number): Float64Array {
  checkInteger(N, 'N', 0);
  checkInteger(M, 'M', 2);
  const length = (M - 1) * (N + 1) + 1;
  checkOutputSize(length, `bsplineMask(${N}, ${M})`);
  if ((N + 1) * length * M > MAX_WORK) {
    throw new RangeError(`bsplineMask: N = ${N} with M = ${M} is too much work; keep (N+1)·((M−1)(N+1)+1)·M ≤ 2^27.`);
  }
  let coefficients: Float64Array;
  if ((N + 1) * length <= EXACT_LIMIT * 64) {
    const denominator = BigInt(M) ** BigInt(N);
    coefficients = Float64Array.from(boxPowerCoefficients(N, M), (c) => ratio(c, denominator));
  } else {
    coefficients = boxPowerFloat(N, M);
  }
  return coefficients;
}

/** m when the mask is M^−m (1 + z + … + z^(M−1))^(m+1), the B-spline B_m, to rounding; else null. */
export function bsplineDegree(mask: Mask): number | null {
  const a = mask.coefficients;
  const M = mask.dilation;
  const m = (a.length - 1) / (M - 1) - 1;
  if (!Number.isInteger(m) || m < 0 || m > 200) return null;
  const b = bsplineMask(m, M).coefficients;
  const scale = Math.max(...b);
  return b.every((v, k) => Math.abs(v - a[k]!) <= 1e-13 * scale) ? m : null;
}
