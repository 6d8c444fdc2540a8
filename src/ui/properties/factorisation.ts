import { toFraction } from '../../text/fraction';
import { boxSum } from '../../schemes/index';
import { frac, mi, mn, mo, row, sup, type MathNode } from '../../schemes/mathTree';
import { localNumber } from '../format/localNumber';

/** More terms than this are shortened with an ellipsis, so that a long q cannot flood the panel. */
export const MAX_TERMS = 8;
/** A coefficient this much smaller than q's largest is rounding noise of the division, not a term. */
const NOISE = 1e-12;

/** p(z) = (1 + z + … + z^(M−1))^r · q(z): the symbol with its r box factors taken out (docs/math.md, "Properties the panel shows"). */
export function factorisation(factors: number, dilation: number): MathNode {
  const box = row(mo('('), boxSum(dilation), mo(')'));
  const boxes = factors === 0 ? [] : [factors === 1 ? box : sup(box, mn(String(factors))), mo('·')];
  return row(mi('p'), call('z'), mo('='), ...boxes, mi('q'), call('z'));
}

/** q(z) = q₀ + q₁ z + … with each coefficient as its simple fraction when it has one, else to four digits. */
export function remainderPolynomial(q: ArrayLike<number>): MathNode {
  return row(mi('q'), call('z'), mo('='), ...polynomialTerms(q));
}

/** The terms of Σ q_k z^k with signs as operators, zero and noise terms left out, at most MAX_TERMS of them. */
export function polynomialTerms(q: ArrayLike<number>): MathNode[] {
  let largest = 0;
  for (let k = 0; k < q.length; k++) largest = Math.max(largest, Math.abs(q[k]!));
  const kept: number[] = [];
  for (let k = 0; k < q.length; k++) if (Math.abs(q[k]!) > NOISE * largest) kept.push(k);
  if (kept.length === 0) return [mn('0')];
  const shown = kept.length > MAX_TERMS ? [...kept.slice(0, MAX_TERMS - 1), kept[kept.length - 1]!] : kept;
  const out: MathNode[] = [];
  shown.forEach((k, i) => {
    const c = q[k]!;
    if (i > 0 && shown.length < kept.length && i === shown.length - 1) out.push(mo('+'), mo('⋯'));
    if (i > 0) out.push(mo(c < 0 ? '−' : '+'));
    else if (c < 0) out.push(mo('−'));
    const magnitude = Math.abs(c);
    if (k === 0 || magnitude !== 1) out.push(coefficient(magnitude));
    if (k >= 1) out.push(k === 1 ? mi('z') : sup(mi('z'), mn(String(k))));
  });
  return out;
}

/** A non-negative coefficient: p/q as a built-up fraction when it is a simple rational, else four digits. */
export function coefficient(magnitude: number): MathNode {
  const fraction = toFraction(magnitude);
  if (fraction === null) return mn(localNumber(magnitude, 4));
  if (fraction.denominator === 1) return mn(String(fraction.numerator));
  return frac(mn(String(fraction.numerator)), mn(String(fraction.denominator)));
}

function call(argument: string): MathNode {
  return row(mo('('), mi(argument), mo(')'));
}
