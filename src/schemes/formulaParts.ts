import { list, mi, mn, mo, num, row, sub, sup, type MathNode } from './mathTree';

/** 1 + z + … + z^(M−1) with M put in: 1 + z for M = 2, 1 + z + z² for M = 3, else with an ellipsis. */
export function boxSum(M: number): MathNode {
  const terms: MathNode[] = [mn('1'), mo('+'), mi('z')];
  if (M === 3) terms.push(mo('+'), sup(mi('z'), mn('2')));
  if (M >= 4) terms.push(mo('+'), mo('…'), mo('+'), sup(mi('z'), mn(String(M - 1))));
  return row(...terms);
}

/** b_{indices}: a B-spline mask coefficient. */
export const b = (...indices: MathNode[]): MathNode => sub(mi('b'), list(...indices));
export const eq = (left: MathNode, ...right: MathNode[]): MathNode => row(left, mo('='), ...right);
export const power = (base: MathNode, exponent: MathNode, p: number): MathNode => (p === 1 ? base : sup(base, exponent));
export const symbolSum = (coefficient: MathNode): MathNode => row(sub(mo('∑'), mi('k')), coefficient, sup(mi('z'), mi('k')));
export const two = (exponent: MathNode): MathNode => sup(mn('2'), exponent);

/**
 * Σ c_i·x_i with each sign written as the operator between terms; a zero term is left out and a
 * coefficient 1 is not written, so that h = 1 reads a_k = b_{k,N,M}, the B-spline.
 */
export function linearCombination(terms: readonly (readonly [number, MathNode])[]): MathNode[] {
  const out: MathNode[] = [];
  for (const [c, x] of terms) {
    if (c === 0) continue;
    if (out.length > 0) out.push(mo(c < 0 ? '−' : '+'));
    else if (c < 0) out.push(mo('−'));
    if (Math.abs(c) !== 1) out.push(num(Math.abs(c)), mo('·'));
    out.push(x);
  }
  return out.length > 0 ? out : [mn('0')];
}
