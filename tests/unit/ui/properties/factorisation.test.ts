import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { factorisation, MAX_TERMS, polynomialTerms, remainderPolynomial } from '../../../../src/ui/properties/factorisation';
import { mathText, row } from '../../../../src/ui/properties/mathTree';
import { evaluate, rightSide } from '../propertiesMathEval';

describe('factorisation', () => {
  it('factorisation(r, M) writes p(z) = (1 + z + … + z^(M−1))^r · q(z)', () => {
    expect(mathText(factorisation(2, 3))).toBe('p(z)=(1+z+z^2)^2·q(z)');
    expect(mathText(factorisation(1, 2))).toBe('p(z)=(1+z)·q(z)');
    expect(mathText(factorisation(4, 5))).toBe('p(z)=(1+z+…+z^4)^4·q(z)');
    expect(mathText(factorisation(0, 2))).toBe('p(z)=q(z)');
  });

  it('factorisation(r, 2) evaluates to (1 + z)^r · q at any z', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 6 }), fc.double({ min: -2, max: 2, noNaN: true }), (r, z) => {
        const right = rightSide(factorisation(r, 2));
        const q = 0.75;
        const value = evaluate({ tag: 'mrow', children: replaceQ(right, q) }, { z });
        expect(value).toBeCloseTo((1 + z) ** r * q, 9);
      }),
    );
  });
});

/** The right side's tokens with q(z) replaced by the number q, so that the evaluator can read it. */
function replaceQ(right: ReturnType<typeof rightSide>, q: number) {
  if (right.tag !== 'mrow') throw new Error('expected a row');
  const tokens = [...right.children];
  const at = tokens.findIndex((t) => t.tag === 'mi' && t.text === 'q');
  tokens.splice(at, 2, { tag: 'mn', text: String(q) });
  return tokens;
}

describe('remainderPolynomial', () => {
  it("remainderPolynomial writes Pitolli h = 0.5, N = 2, M = 3's q = (1 + 4z + z²)/18 with exact fractions", () => {
    expect(mathText(remainderPolynomial([1 / 18, 4 / 18, 1 / 18]))).toBe('q(z)=1/18+2/9z+1/18z^2');
  });

  it('remainderPolynomial writes signs as operators, drops unit coefficients and zero or noise terms', () => {
    expect(mathText(remainderPolynomial([-0.5, 0, 1]))).toBe('q(z)=−1/2+z^2');
    expect(mathText(remainderPolynomial([1e-20, 1, -1]))).toBe('q(z)=z−z^2');
    expect(mathText(remainderPolynomial([0.125]))).toBe('q(z)=1/8');
    expect(mathText(remainderPolynomial([0, 0]))).toBe('q(z)=0');
    expect(mathText(remainderPolynomial([Math.SQRT2]))).toBe('q(z)=1.414');
  });

  it('polynomialTerms shows at most MAX_TERMS terms, with an ellipsis before the last', () => {
    const text = mathText(row(...polynomialTerms(new Float64Array(20).fill(1))));
    expect(text.match(/[+−]/g)?.length).toBe(MAX_TERMS);
    expect(text.endsWith('+⋯+z^19')).toBe(true);
  });

  it('the written q evaluates to Σ q_k z^k for coefficients that are simple fractions', () => {
    const coefficient = fc.integer({ min: -64, max: 64 }).map((n) => n / 16);
    fc.assert(
      fc.property(fc.array(coefficient, { minLength: 1, maxLength: MAX_TERMS }), fc.double({ min: -2, max: 2, noNaN: true }), (q, z) => {
        const value = evaluate(rightSide(remainderPolynomial(q)), { z });
        const expected = q.reduce((sum, c, k) => sum + c * z ** k, 0);
        expect(value).toBeCloseTo(expected, 9);
      }),
    );
  });
});
