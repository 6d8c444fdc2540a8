import { blockValues } from './internal/blendingCurve';
import { realSchur } from './eigen';
import { totalPositivityOf } from './internal/totalPositivity';
import { checkInteger, checkOutputSize } from './internal/limits';
import { solve, zeros, type Matrix } from './internal/linalg';
import { refinableValues } from './refinable';
import { checkMask, checkSumRule, isSymmetric, supportLength } from './support';
import type { Mask } from './types';

/** The blending B-basis b_0 … b_(n−1) sampled on the grid x of [α, β], and C with b_i = Σ_j C_ij u_j. */
export interface BlendingBBasis {
  readonly x: Float64Array;
  readonly basis: Float64Array[];
  readonly C: Float64Array[];
}

/**
 * C in block-diagonal form: the square blocks hold the rows near the two ends (one block when the
 * interval is so short that they overlap); every other row of C is the identity row.
 */
export interface BBasisBlocks {
  readonly n: number;
  readonly blocks: readonly BBasisBlock[];
}

/**
 * Rows start … start + rows.length − 1 of C; also as the elimination made them, so that it can be replayed on
 * function values: f_target ← f_target − ratio·f_source in order from f = u, then b_row = scales[row]·f_row
 * (rows counted from start). On values each step's result stays bounded, whereas the entries of C grow like m!.
 */
export interface BBasisBlock {
  readonly start: number;
  readonly rows: Float64Array[];
  readonly steps: readonly { readonly target: number; readonly source: number; readonly ratio: number }[];
  readonly scales: Float64Array;
}

type Step = BBasisBlock['steps'][number];

const MAX_SUPPORT = 40;
const EPS = Number.EPSILON;
// A coordinate within this many noise bounds of zero is taken to be zero.
const SAFETY = 4;

/** Number of start functions u_i = φ(x − i), i = α−L+1 … β−1, on [α, β]: n = β − α + L − 1 (§2, (10)). */
export function bBasisSize(mask: Mask, alpha: number, beta: number): number {
  checkMask(mask);
  checkInterval(alpha, beta);
  return beta - alpha + supportLength(mask) - 1;
}

/**
 * The matrix C of the blending B-basis b = C·u on [α, β] (§3): Carnicer–Peña elimination at both ends,
 * with the infima taken as exact end limits, then scaled so that Σ b_i = 1. Costs O(L³) for any n.
 */
export function bBasisBlocks(mask: Mask, alpha: number, beta: number, options: { readonly totallyPositive?: boolean } = {}): BBasisBlocks {
  const n = bBasisSize(mask, alpha, beta);
  try {
    return eliminate(mask, n);
  } catch (error) {
    // Where a theorem proves the start basis TP, a failed sign test is rounding, not a property of φ.
    if (options.totallyPositive && error instanceof RangeError && error.message.startsWith('the start basis')) {
      throw new RangeError(`the blending B-basis cannot be computed accurately for this mask (support L = ${supportLength(mask)}): its end limits drown in rounding.`, { cause: error });
    }
    throw error;
  }
}

function eliminate(mask: Mask, n: number): BBasisBlocks {
  const L = checkBBasisMask(mask);
  const blocks = n >= 2 * L ? [identityBlock(0, L), identityBlock(n - L, L)] : [identityBlock(0, n)];
  const first = blocks[0]!;
  const last = blocks[blocks.length - 1]!;
  const leftFlag = endFlag(mask.coefficients, mask.dilation, L);
  const rightFlag = isSymmetric(mask) ? leftFlag : endFlag(Float64Array.from(mask.coefficients).reverse(), mask.dilation, L);
  const firstSteps: Step[] = [];
  eliminateAtEnd(
    Array.from({ length: L }, (_, k) => k),
    first.rows,
    (row) => Float64Array.from({ length: L }, (_, s) => row[L - 1 - s]!),
    leftFlag,
    firstSteps,
  );
  const offset = n - L - last.start;
  const lastSteps: Step[] = blocks.length === 1 ? firstSteps : [];
  eliminateAtEnd(
    Array.from({ length: L }, (_, k) => last.rows.length - 1 - k),
    last.rows,
    (row) => Float64Array.from({ length: L }, (_, s) => row[offset + s]!),
    rightFlag,
    lastSteps,
  );
  return {
    n,
    blocks: blocks.map((block, b) => ({ ...block, steps: b === 0 ? firstSteps : lastSteps, scales: normalise(block.rows) })),
  };
}

/** The n × n matrix C of the blending B-basis on [α, β] (§3), b_i = Σ_j C_ij φ(x − (α−L+1) − j). */
export function bBasisMatrix(mask: Mask, alpha: number, beta: number): Float64Array[] {
  const n = bBasisSize(mask, alpha, beta);
  checkOutputSize(n * n, `bBasisMatrix on [${alpha}, ${beta}]`);
  return denseMatrix(bBasisBlocks(mask, alpha, beta));
}

/**
 * The blending B-basis on [α, β] (§3) sampled exactly at x = α + i/M^level, with its matrix C
 * over the start basis u_j = φ(x − (α−L+1) − j).
 */
export function blendingBBasis(mask: Mask, alpha: number, beta: number, level: number): BlendingBBasis {
  const n = bBasisSize(mask, alpha, beta);
  checkInteger(level, 'level', 0);
  const L = supportLength(mask);
  const grow = mask.dilation ** level;
  const count = (beta - alpha) * grow + 1;
  checkOutputSize(count * (n + 1) + n * n, `blendingBBasis on [${alpha}, ${beta}] at level ${level}`);
  const C = bBasisBlocks(mask, alpha, beta);
  const phi = refinableValues(mask, level).y;
  const x = Float64Array.from({ length: count }, (_, g) => alpha + g / grow);
  // u_j(α + g/M^level) = φ((L−1−j) + g/M^level), the entry (L−1−j)·M^level + g of phi.
  const u = (j: number): Float64Array =>
    Float64Array.from({ length: count }, (_, g) => phi[(L - 1 - j) * grow + g] ?? 0);
  const basis = Array.from({ length: n }, (_, j) => u(j));
  // The rows of C are replayed on the values (blockValues), which keeps the digits that C's large entries would cancel.
  for (const block of C.blocks) {
    const rows = block.rows.map(() => new Float64Array(count));
    const values = new Float64Array(block.rows.length);
    for (let g = 0; g < count; g++) {
      blockValues(block, values, (i) => basis[i]![g]!);
      values.forEach((v, r) => (rows[r]![g] = v));
    }
    rows.forEach((row, r) => (basis[block.start + r] = row));
  }
  return { x, basis, C: denseMatrix(C) };
}

/** Cᵀ P for `dim`-vectors P_0 … P_(n−1): the coefficients of Σ P_i b_i in the start basis (§3). */
export function transposeApply({ n, blocks }: BBasisBlocks, points: Float64Array, dim: number): Float64Array {
  if (!Number.isInteger(dim) || dim < 1) throw new RangeError(`dim must be an integer ≥ 1, got ${String(dim)}.`);
  if (!(points instanceof Float64Array)) throw new RangeError('points must be a Float64Array.');
  if (points.length !== n * dim) throw new RangeError(`points must hold ${n} vectors of ${dim} numbers, got length ${points.length}.`);
  const out = Float64Array.from(points);
  for (const { start, rows } of blocks) {
    for (let c = 0; c < rows.length; c++) {
      for (let d = 0; d < dim; d++) {
        let s = 0;
        rows.forEach((row, r) => (s += row[c]! * points[(start + r) * dim + d]!));
        out[(start + c) * dim + d] = s;
      }
    }
  }
  return out;
}

/** The dense n × n form of C. */
export function denseMatrix({ n, blocks }: BBasisBlocks): Float64Array[] {
  const C = zeros(n, n);
  for (let i = 0; i < n; i++) C[i]![i] = 1;
  for (const { start, rows } of blocks) {
    rows.forEach((row, r) => {
      C[start + r]!.fill(0);
      C[start + r]!.set(row, start);
    });
  }
  return C;
}

function checkInterval(alpha: number, beta: number): void {
  if (!Number.isSafeInteger(alpha)) throw new RangeError(`alpha must be an integer, got ${String(alpha)}.`);
  if (!Number.isSafeInteger(beta)) throw new RangeError(`beta must be an integer, got ${String(beta)}.`);
  if (!(alpha < beta)) throw new RangeError(`alpha and beta must satisfy alpha < beta, got alpha = ${alpha}, beta = ${beta}.`);
}

function checkBBasisMask(mask: Mask): number {
  checkSumRule(mask);
  if ((mask.coefficients.length - 1) % (mask.dilation - 1) !== 0) {
    throw new RangeError('mask: its support K/(M−1) is not a whole number of steps, so the blending B-basis of §3 does not apply.');
  }
  // A family's masks are tested by the elimination itself; a mask without one must bring a theorem.
  if (!mask.source || mask.source.family === 'custom') {
    const { proven, reason } = totalPositivityOf(mask);
    if (!proven) throw new RangeError(`mask: the blending B-basis needs a totally positive φ, and ${reason.charAt(0).toLowerCase()}${reason.slice(1)}`);
  }
  const L = supportLength(mask);
  const a = mask.coefficients;
  if (L > MAX_SUPPORT) throw new RangeError(`mask support L must be at most ${MAX_SUPPORT} for the B-basis, got ${L}.`);
  if (a[0] === 0 || a[a.length - 1] === 0) {
    throw new RangeError('mask end coefficients a_0 and a_K must be nonzero for the B-basis: otherwise a start function vanishes on [α, β].');
  }
  return L;
}

function identityBlock(start: number, size: number): { readonly start: number; readonly rows: Float64Array[] } {
  const rows = zeros(size, size);
  for (let i = 0; i < size; i++) rows[i]![i] = 1;
  return { start, rows };
}

/** The ordered Schur vectors q_k of A0 and, per k, the rounding noise of w·q_k for a unit w. */
interface EndFlag {
  readonly vectors: Float64Array[];
  readonly noise: Float64Array;
}

/** A function's coordinates w·q_k near one end, each with a bound on its accumulated rounding. */
interface Coordinates {
  readonly value: Float64Array;
  readonly noise: Float64Array;
}

/**
 * The ordered Schur vectors q_0 … q_(L−1) of A0[t][s] = a_(Mt−s), the matrix with v(y/M) = A0·v(y) for
 * v(y) = (φ(y+s))_(s=0..L−1). q_0 … q_k span the eigenvectors e_0 … e_k of the k+1 largest |λ|, so a w that
 * annihilates e_0 … e_(k−1) has w·e_k = w·q_k times a factor that depends on k only: the ratios are the same.
 * Unlike the eigenvectors, the q_k are orthonormal, which keeps the coordinates w·q_k well conditioned.
 */
function endFlag(a: Float64Array, M: number, L: number): EndFlag {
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

/**
 * Carnicer–Peña elimination at one end, in place. `rows[order[k]]` is the k-th row counted from that end,
 * and `weights(row)` the vector w with f = w·v(y) near the end. For j = 0 … L−2 and k = L−1 down to j+1:
 * f_k ← f_k − r·f_(k−1), r = inf f_k/f_(k−1) = lim at the end (docs/math.md, "The exact end limit"); each is
 * appended to `steps`.
 */
function eliminateAtEnd(order: number[], rows: Float64Array[], weights: (row: Float64Array) => Float64Array, flag: EndFlag, steps: Step[]): void {
  const group = order.map((i) => rows[i]!);
  const L = group.length;
  // Row operations act linearly on the coordinates, so they are updated alongside the rows.
  const coords = group.map((row): Coordinates => {
    const w = weights(row);
    const size = Math.hypot(...w);
    return {
      value: Float64Array.from(flag.vectors, (q) => dot(w, q)),
      noise: Float64Array.from(flag.vectors, (q, k) => size * flag.noise[k]! + L * EPS * absoluteDot(w, q)),
    };
  });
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
function leadingIndex({ value, noise }: Coordinates): number {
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
