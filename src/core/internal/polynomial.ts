/** Polynomials as coefficient arrays p[k] = coefficient of z^k. */

/** p(z) at a complex z = re + i·im by Horner's rule; also returns Σ |p_k| |z|^k, the scale of its rounding error. */
export function evaluateAt(p: ArrayLike<number>, re: number, im: number): { re: number; im: number; scale: number } {
  let vr = 0;
  let vi = 0;
  let scale = 0;
  const modulus = Math.hypot(re, im);
  for (let k = p.length - 1; k >= 0; k--) {
    const t = vr * re - vi * im + p[k]!;
    vi = vr * im + vi * re;
    vr = t;
    scale = scale * modulus + Math.abs(p[k]!);
  }
  return { re: vr, im: vi, scale };
}

/**
 * Whether (1 + z + … + z^(M−1))^(order+1) divides p, given that the power `order` does: the order-th
 * Taylor coefficient p^(order)(ω)/order! vanishes at every M-th root of unity ω ≠ 1.
 * Testing the original coefficients keeps the test well conditioned for high powers, where repeated
 * division would double the relative rounding error at each step. Each term C(k, order)·p_k is
 * scaled by 1/C(K, order) so that nothing overflows.
 */
export function boxDividesAgain(p: ArrayLike<number>, M: number, order: number, tolerance: number): boolean {
  const K = p.length - 1;
  if ((order + 1) * (M - 1) > K) return false;
  const weight = new Float64Array(K + 1);
  weight[K] = 1;
  for (let k = K; k > order; k--) weight[k - 1] = (weight[k]! * (k - order)) / k;
  for (let j = 1; j < M; j++) {
    let re = 0;
    let im = 0;
    let scale = 0;
    for (let k = order; k <= K; k++) {
      const w = weight[k]! * p[k]!;
      const angle = (2 * Math.PI * j * ((k - order) % M)) / M;
      re += w * Math.cos(angle);
      im += w * Math.sin(angle);
      scale += Math.abs(w);
    }
    if (!(Math.hypot(re, im) <= tolerance * scale)) return false;
  }
  return true;
}

/**
 * The quotient p / (1 + z + … + z^(M−1)) for a p that the box divides.
 * The low half comes from dividing upwards from z^0 and the high half from dividing downwards from the
 * leading term, so that each coefficient is built from its own end and tiny end coefficients stay accurate.
 */
export function divideByBox(p: ArrayLike<number>, M: number): Float64Array {
  const d = p.length - M;
  const up = new Float64Array(d + 1);
  const down = new Float64Array(d + 1);
  for (let k = 0; k <= d; k++) {
    let s = p[k]!;
    for (let j = 1; j < M && k - j >= 0; j++) s -= up[k - j]!;
    up[k] = s;
  }
  for (let k = d; k >= 0; k--) {
    let s = p[k + M - 1]!;
    for (let j = 1; j < M && k + j <= d; j++) s -= down[k + j]!;
    down[k] = s;
  }
  return Float64Array.from({ length: d + 1 }, (_, k) => (2 * k <= d ? up[k]! : down[k]!));
}

/** The largest c with (1 + z + … + z^(M−1))^c dividing p, and the remaining factor q = p / box^c. */
export function boxFactorization(p: ArrayLike<number>, M: number, tolerance = 1e-9): { factors: number; remainder: Float64Array } {
  let factors = 0;
  while (boxDividesAgain(p, M, factors, tolerance)) factors++;
  let q: Float64Array = Float64Array.from(p);
  for (let c = 0; c < factors; c++) q = divideByBox(q, M);
  return { factors, remainder: q };
}

/** Indices of the first and the last nonzero coefficient (−1, −1 for the zero polynomial). */
export function nonzeroRange(p: ArrayLike<number>): { low: number; high: number } {
  let low = 0;
  while (low < p.length && p[low] === 0) low++;
  if (low === p.length) return { low: -1, high: -1 };
  let high = p.length - 1;
  while (p[high] === 0) high--;
  return { low, high };
}
