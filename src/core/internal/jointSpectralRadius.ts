import type { Matrix } from './linalg';
import { spectralRadius } from './spectralRadius';

const MAX_WORDS = 2048;

/**
 * Bounds on ρ∞(S_d) = lim ‖S_d^L‖∞^(1/L), the joint spectral radius of the subdivision operator
 * (S_d f)_i = Σ_j d_(i−Mj) f_j. S_d^L has the mask d(z)·d(z^M)⋯d(z^(M^(L−1))), the impulse after L steps,
 * and its norm is the largest sum of |coefficients| over one residue class mod M^L: an upper bound.
 * On the windows (f_q, f_(q−1), …, f_(q−w+1)), w = ⌈deg d/(M−1)⌉, a step acts by the matrices
 * D_ε[u][t] = d_(Mt+ε−u), so ρ(D_(ε_1)⋯D_(ε_ℓ))^(1/ℓ) ≤ ρ∞(S_d) for every word: a lower bound.
 */
export interface RadiusBound {
  readonly value: number;
  /** The power L (upper bound) or the word length ℓ (lower bound) that gave it. */
  readonly length: number;
}

/** The window matrices D_0 … D_(M−1) of the mask d. */
export function windowMatrices(d: ArrayLike<number>, M: number): Matrix[] {
  const w = Math.max(1, Math.ceil((d.length - 1) / (M - 1)));
  return Array.from({ length: M }, (_, e) =>
    Array.from({ length: w }, (_, u) => Float64Array.from({ length: w }, (_, t) => d[M * t + e - u] ?? 0)),
  );
}

/** Largest ρ(product)^(1/ℓ) over the Lyndon words of length ℓ ≤ maxLength (every cyclic class once), within `work` flops. */
export function lowerRadius(d: ArrayLike<number>, M: number, work = 4e6): RadiusBound {
  const w = Math.max(1, Math.ceil((d.length - 1) / (M - 1)));
  if (12 * M * w ** 3 > work) return { value: 0, length: 0 };
  const D = windowMatrices(d, M);
  const cost = 12 * w ** 3 + 1;
  let best: RadiusBound = { value: 0, length: 1 };
  let words = 0;
  // Words up to the longest length whose count and cost fit: products of a few matrices decide most masks.
  let maxLength = 1;
  for (let total = M; maxLength < 16; maxLength++) {
    total += M ** (maxLength + 1);
    if (total > MAX_WORDS || total * cost > work) break;
  }
  const word: number[] = [];
  const visit = (product: Matrix): void => {
    if (isLyndon(word)) {
      const r = spectralRadius(product);
      words++;
      if (Number.isFinite(r)) {
        const value = r ** (1 / word.length);
        if (value > best.value * (1 + 1e-12)) best = { value, length: word.length };
      }
    }
    if (word.length === maxLength) return;
    for (let e = 0; e < M; e++) {
      word.push(e);
      visit(multiply(D[e]!, product));
      word.pop();
    }
  };
  for (let e = 0; e < M; e++) {
    word.push(e);
    visit(D[e]!);
    word.pop();
  }
  return words > 0 ? best : { value: 0, length: 0 };
}

/** How far upperRadius steps: the norm it looks for, its budget in multiply-adds, and the mask length it settles at. */
export interface UpperRadiusOptions {
  readonly target?: number;
  readonly work?: number;
  readonly settle?: number;
}

/**
 * min over L of ‖S_d^L‖∞^(1/L), stepping L up while the next step costs at most `work` multiply-adds.
 * Stops early after the first L with ‖S_d^L‖∞ < target once the mask is `settle` long, so that a proof is cheap.
 */
export function upperRadius(
  d: ArrayLike<number>,
  M: number,
  { target = 1, work = 2 ** 21, settle = 2 ** 11 }: UpperRadiusOptions = {},
): RadiusBound & { readonly below: RadiusBound | null } {
  let c: Float64Array = Float64Array.from(d);
  let best: RadiusBound = { value: Infinity, length: 0 };
  let below: RadiusBound | null = null;
  let period = M;
  for (let L = 1; L <= 64; L++) {
    if (L > 1) {
      c = step(c, d, M);
      period *= M;
    }
    const norm = residueNorm(c, period);
    const value = norm ** (1 / L);
    if (value < best.value) best = { value, length: L };
    if (below === null && norm < target) below = { value: norm, length: L };
    if (below !== null && c.length >= settle) break;
    if (c.length * d.length > work || !Number.isFinite(norm)) break;
  }
  return { ...best, below };
}

/** The mask of S_d once more: next(z) = d(z)·c(z^M). */
function step(c: Float64Array, d: ArrayLike<number>, M: number): Float64Array {
  const next = new Float64Array(M * (c.length - 1) + d.length);
  for (let j = 0; j < c.length; j++) {
    const cj = c[j]!;
    if (cj === 0) continue;
    for (let t = 0; t < d.length; t++) next[M * j + t]! += cj * d[t]!;
  }
  return next;
}

/** max over residues r mod `period` of Σ_j |c_(r + period·j)|. */
function residueNorm(c: Float64Array, period: number): number {
  let largest = 0;
  for (let r = 0; r < Math.min(period, c.length); r++) {
    let s = 0;
    for (let i = r; i < c.length; i += period) s += Math.abs(c[i]!);
    largest = Math.max(largest, s);
  }
  return largest;
}

function multiply(A: Matrix, B: Matrix): Matrix {
  const n = A.length;
  return A.map((row) => {
    const out = new Float64Array(n);
    for (let k = 0; k < n; k++) {
      const v = row[k]!;
      if (v === 0) continue;
      const Bk = B[k]!;
      for (let j = 0; j < n; j++) out[j]! += v * Bk[j]!;
    }
    return out;
  });
}

/** Whether the word is strictly smaller than each of its proper rotations. */
function isLyndon(word: readonly number[]): boolean {
  const n = word.length;
  for (let shift = 1; shift < n; shift++) {
    for (let i = 0; i < n; i++) {
      const a = word[i]!;
      const b = word[(i + shift) % n]!;
      if (a < b) break;
      if (a > b || i === n - 1) return false;
    }
  }
  return true;
}
