import { realSchur } from './eigen';
import { isSymmetric } from './maskShape';
import type { BBasisBlock, BBasisBlocks, CheckedMask } from './types';
import { solve, zeros, type Matrix } from './linalg';

type Step = BBasisBlock['steps'][number];

const EPS = Number.EPSILON;
// A coordinate within this many noise bounds of zero is taken to be zero.
const SAFETY = 4;

/**
 * The blocks of C for a mask of support L (checked for the B-basis): Carnicer–Peña elimination at both ends
 * with the infima taken as exact end limits (§3), then scaled so that Σ b_i = 1.
 */
export function eliminate(mask: CheckedMask, n: number, L: number): BBasisBlocks {
  const blocks = n >= 2 * L ? [identityBlock(0, L), identityBlock(n - L, L)] : [identityBlock(0, n)];
  const first = blocks[0]!;
  const last = blocks[blocks.length - 1]!;
  const leftFlag = endFlag(mask.coefficients, mask.dilation, L);
  const rightFlag = isSymmetric(mask) ? leftFlag : endFlag(Float64Array.from(mask.coefficients).reverse(), mask.dilation, L);
  const firstSteps: Step[] = [];
  eliminateAtEnd(first.rows, firstSteps, {
    order: Array.from({ length: L }, (_, k) => k),
    weights: (row) => Float64Array.from({ length: L }, (_, s) => row[L - 1 - s]!),
    flag: leftFlag,
  });
  const offset = n - L - last.start;
  const lastSteps: Step[] = blocks.length === 1 ? firstSteps : [];
  eliminateAtEnd(last.rows, lastSteps, {
    order: Array.from({ length: L }, (_, k) => last.rows.length - 1 - k),
    weights: (row) => Float64Array.from({ length: L }, (_, s) => row[offset + s]!),
    flag: rightFlag,
  });
  return {
    n,
    blocks: blocks.map((block, b) => ({ ...block, steps: b === 0 ? firstSteps : lastSteps, scales: normalise(block.rows) })),
  };
}

function identityBlock(start: number, size: number): { readonly start: number; readonly rows: Float64Array[] } {
  const rows = zeros(size, size);
  for (let i = 0; i < size; i++) rows[i]![i] = 1;
  return { start, rows };
}

/** The ordered Schur vectors q_k of A0 and, per k, the rounding noise of w·q_k for a unit w. */
export interface EndFlag {
  readonly vectors: Float64Array[];
  readonly noise: Float64Array;
}

/** A function's coordinates w·q_k near one end, each with a bound on its accumulated rounding. */
export interface Coordinates {
  readonly value: Float64Array;
  readonly noise: Float64Array;
}

/**
 * The ordered Schur vectors q_0 … q_(L−1) of A0[t][s] = a_(Mt−s), the matrix with v(y/M) = A0·v(y) for
 * v(y) = (φ(y+s))_(s=0..L−1). q_0 … q_k span the eigenvectors e_0 … e_k of the k+1 largest |λ|, so a w that
 * annihilates e_0 … e_(k−1) has w·e_k = w·q_k times a factor that depends on k only: the ratios are the same.
 * Unlike the eigenvectors, the q_k are orthonormal, which keeps the coordinates w·q_k well conditioned.
 */
export function endFlag(a: Float64Array, M: number, L: number): EndFlag {
  const A0: Matrix = Array.from({ length: L }, (_, t) => Float64Array.from({ length: L }, (_, s) => a[M * t - s] ?? 0));
  let schur;
  try {
    schur = realSchur(A0);
  } catch {
    throw new RangeError('the start basis is not totally positive for this mask: its end matrix A0 has complex eigenvalues.');
  }
  const { T, Q } = schur;
  const norm = Math.max(...A0.map((row) => row.reduce((s, v) => s + Math.abs(v), 0)));
  // q_k moves by about ‖δA0‖ / (distance from λ_k to the other eigenvalues) under a backward error δA0.
  // A cluster closer than √ε is one invariant subspace as far as rounding can tell; its q_k are taken as computed.
  const noise = Float64Array.from(T, (row, k) => {
    let gap = Infinity;
    T.forEach((other, j) => j !== k && (gap = Math.min(gap, Math.abs(row[k]! - other[j]!))));
    return 8 * L * EPS * norm * (1 + norm / Math.max(gap, Math.sqrt(EPS) * norm));
  });
  return { vectors: Array.from({ length: L }, (_, k) => Float64Array.from(Q, (row) => row[k]!)), noise };
}

/** The coordinates w·q_k of f = w·v(y) near an end, each with a bound on its rounding. */
export function coordinates(w: Float64Array, flag: EndFlag): Coordinates {
  const size = Math.hypot(...w);
  return {
    value: Float64Array.from(flag.vectors, (q) => dot(w, q)),
    noise: Float64Array.from(flag.vectors, (q, k) => size * flag.noise[k]! + w.length * EPS * absoluteDot(w, q)),
  };
}

/** One end of a block: `rows[order[k]]` is the k-th row counted from it, `weights(row)` the w with f = w·v(y) near it. */
interface BlockEnd {
  readonly order: readonly number[];
  readonly weights: (row: Float64Array) => Float64Array;
  readonly flag: EndFlag;
}

/**
 * Carnicer–Peña elimination of `rows` at one end, in place. For j = 0 … L−2 and k = L−1 down to j+1:
 * f_k ← f_k − r·f_(k−1), r = inf f_k/f_(k−1) = lim at the end (docs/math.md, "The exact end limit"); each is
 * appended to `steps`.
 */
function eliminateAtEnd(rows: Float64Array[], steps: Step[], { order, weights, flag }: BlockEnd): void {
  const group = order.map((i) => rows[i]!);
  const L = group.length;
  // Row operations act linearly on the coordinates, so they are updated alongside the rows.
  const coords = group.map((row) => coordinates(weights(row), flag));
  for (let j = 0; j < L - 1; j++) {
    for (let k = L - 1; k > j; k--) {
      const { value: r, index } = endRatio(coords[k]!, coords[k - 1]!);
      if (r === 0) continue;
      steps.push({ target: order[k]!, source: order[k - 1]!, ratio: r });
      const row = group[k]!;
      const below = group[k - 1]!;
      for (let c = 0; c < row.length; c++) row[c]! -= r * below[c]!;
      const { value: g, noise } = coords[k]!;
      const { value: h, noise: hNoise } = coords[k - 1]!;
      for (let e = 0; e < g.length; e++) {
        noise[e]! += r * hNoise[e]! + EPS * (Math.abs(g[e]!) + r * Math.abs(h[e]!));
        g[e]! -= r * h[e]!;
      }
      g[index] = 0;
    }
  }
}

/** lim (w1·v)/(w2·v) at the end: (w1·q_k)/(w2·q_k) for the first Schur vector q_k that w2 does not annihilate. */
function endRatio(f1: Coordinates, f2: Coordinates): { value: number; index: number } {
  const k2 = leadingIndex(f2);
  if (k2 < 0) throw new RangeError('the start basis is not linearly independent near an end of [α, β] for this mask.');
  const k1 = leadingIndex(f1);
  if (k1 >= 0 && k1 < k2) throw notTotallyPositive();
  if (k1 < 0 || k1 > k2) return { value: 0, index: k2 };
  const value = f1.value[k2]! / f2.value[k2]!;
  if (value < 0) throw notTotallyPositive();
  return { value, index: k2 };
}

/** The first coordinate that stands clearly above its rounding noise, or −1. */
export function leadingIndex({ value, noise }: Coordinates): number {
  return value.findIndex((v, k) => Math.abs(v) > SAFETY * noise[k]!);
}

const NOT_TP = 'the start basis is not totally positive for this mask: an end ratio has no non-negative infimum.';
const notTotallyPositive = () => new RangeError(NOT_TP);

/** Scales the rows of a block by d with Cᵀd = 1, so that the functions sum to 1 (§3); returns each row's factor. */
function normalise(rows: Float64Array[]): Float64Array {
  const size = rows.length;
  // The eliminated rows differ in scale by orders of magnitude; equilibrating them first keeps the pivots honest.
  const largest = Float64Array.from(rows, (row) => row.reduce((m, v) => Math.max(m, Math.abs(v)), 0));
  rows.forEach((row, r) => row.forEach((v, c) => (row[c] = v / largest[r]!)));
  const transpose = Array.from({ length: size }, (_, c) => Float64Array.from(rows, (row) => row[c]!));
  const d = solve(transpose, new Float64Array(size).fill(1));
  if (!d || d.some((v) => !(v > 0))) throw notTotallyPositive();
  rows.forEach((row, r) => row.forEach((v, c) => (row[c] = v * d[r]!)));
  return Float64Array.from(d, (v, r) => v / largest[r]!);
}

function absoluteDot(a: Float64Array, b: Float64Array): number {
  let s = 0;
  for (let i = 0; i < a.length; i++) s += Math.abs(a[i]! * b[i]!);
  return s;
}

function dot(a: Float64Array, b: Float64Array): number {
  let s = 0;
  for (let i = 0; i < a.length; i++) s += a[i]! * b[i]!;
  return s;
}
