import { evaluateAt, nonzeroRange } from './polynomial';
import type { Complex } from './types';

/** Highest degree whose roots are computed: Aberth's method costs O(degree²) per sweep. */
export const MAX_ROOT_DEGREE = 256;
const MAX_SWEEPS = 500;
const EPSILON = 2 ** -52;

/**
 * All complex roots of p (p[k] the coefficient of z^k), with multiplicity, by the Aberth–Ehrlich
 * iteration followed by Newton polishing. A factor z^j gives j exact zeros.
 */
export function polynomialRoots(p: ArrayLike<number>): Complex[] {
  const { low, high } = nonzeroRange(p);
  if (low < 0) throw new RangeError('polynomialRoots: p must not be the zero polynomial.');
  const degree = high - low;
  if (degree > MAX_ROOT_DEGREE) {
    throw new RangeError(`polynomialRoots: degree ${degree} is over the cap; the degree must be at most ${MAX_ROOT_DEGREE}.`);
  }
  const q = Float64Array.from({ length: degree + 1 }, (_, k) => p[low + k]!);
  const zeros: Complex[] = Array.from({ length: low }, () => ({ re: 0, im: 0 }));
  return [...zeros, ...rootsOfTrimmed(q)];
}

function rootsOfTrimmed(q: Float64Array): Complex[] {
  const n = q.length - 1;
  if (n === 0) return [];
  if (n === 1) return [{ re: -q[0]! / q[1]!, im: 0 }];
  if (n === 2) return quadraticRoots(q[2]!, q[1]!, q[0]!);
  const re = new Float64Array(n);
  const im = new Float64Array(n);
  // Start on a circle of the roots' geometric mean modulus, rotated off the real axis.
  const radius = Math.abs(q[0]! / q[n]!) ** (1 / n);
  for (let k = 0; k < n; k++) {
    const angle = (2 * Math.PI * k) / n + 0.4;
    re[k] = radius * Math.cos(angle);
    im[k] = radius * Math.sin(angle);
  }
  const derivative = Float64Array.from({ length: n }, (_, k) => (k + 1) * q[k + 1]!);
  const done = new Uint8Array(n);
  for (let sweep = 0; sweep < MAX_SWEEPS && done.includes(0); sweep++) {
    for (let k = 0; k < n; k++) {
      if (done[k]) continue;
      const v = evaluateAt(q, re[k]!, im[k]!);
      if (Math.hypot(v.re, v.im) <= 4 * n * EPSILON * v.scale) {
        done[k] = 1;
        continue;
      }
      const dv = evaluateAt(derivative, re[k]!, im[k]!);
      const [wr, wi] = divide(v.re, v.im, dv.re, dv.im);
      let sr = 0;
      let si = 0;
      for (let j = 0; j < n; j++) {
        if (j === k) continue;
        const [ir, ii] = divide(1, 0, re[k]! - re[j]!, im[k]! - im[j]!);
        sr += ir;
        si += ii;
      }
      // z ← z − w / (1 − w·s), the Aberth correction.
      const [cr, ci] = divide(wr, wi, 1 - (wr * sr - wi * si), -(wr * si + wi * sr));
      if (!Number.isFinite(cr) || !Number.isFinite(ci)) continue;
      re[k]! -= cr;
      im[k]! -= ci;
    }
  }
  return Array.from({ length: n }, (_, k) => polish(q, derivative, { re: re[k]!, im: im[k]! }));
}

/** The root z after two Newton steps on q, each kept only when it lowers |q(z)|. */
function polish(q: Float64Array, derivative: Float64Array, z: Complex): Complex {
  let { re, im } = z;
  for (let step = 0; step < 2; step++) {
    const v = evaluateAt(q, re, im);
    const dv = evaluateAt(derivative, re, im);
    const [cr, ci] = divide(v.re, v.im, dv.re, dv.im);
    const nr = re - cr;
    const ni = im - ci;
    const nv = evaluateAt(q, nr, ni);
    if (!(Math.hypot(nv.re, nv.im) < Math.hypot(v.re, v.im))) break;
    re = nr;
    im = ni;
  }
  return { re, im };
}

/** Roots of a z² + b z + c (a ≠ 0) without cancellation: the larger root first, then c / (a·larger). */
function quadraticRoots(a: number, b: number, c: number): Complex[] {
  const disc = b * b - 4 * a * c;
  if (disc < 0) {
    const re = -b / (2 * a);
    const im = Math.sqrt(-disc) / (2 * Math.abs(a));
    return [{ re, im: -im }, { re, im }];
  }
  const big = -(b + Math.sign(b || 1) * Math.sqrt(disc)) / (2 * a);
  const small = big === 0 ? 0 : c / (a * big);
  return [{ re: big, im: 0 }, { re: small, im: 0 }];
}

function divide(ar: number, ai: number, br: number, bi: number): [number, number] {
  const d = br * br + bi * bi;
  return [(ar * br + ai * bi) / d, (ai * br - ar * bi) / d];
}
