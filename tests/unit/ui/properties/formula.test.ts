import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { binomial as choose } from '../../../../src/core/internal/binomial';
import { linearCombination, maskFormula } from '../../../../src/ui/properties/formula';
import { mathText, mi, row } from '../../../../src/ui/properties/mathTree';
import { evaluate, joinLines, rightSide } from '../propertiesMathEval';

const instanceText = (scheme: Parameters<typeof maskFormula>[0]): string[] => maskFormula(scheme).instance.map(mathText);

/** b_{k,N,M} from (15) for M = 2 and (16) for M = 3, in exact rationals: zero outside 0 ≤ k ≤ (M−1)(N+1). */
function bspline([k, N, M]: number[]): number {
  if (k! < 0 || k! > (M! - 1) * (N! + 1)) return 0;
  if (M === 2) return choose(N! + 1, k!) / 2 ** N!;
  let sum = 0;
  for (let j = Math.floor((k! + 1) / 2); j <= k!; j++) sum += choose(N! + 1, j) * choose(j, k! - j);
  return sum / 3 ** N!;
}

describe('maskFormula for Pitolli (25)', () => {
  it('maskFormula(pitolli) puts h, 1 − h, N, M and M + N − 4 into a_k = h·b_{k,N,M} + (1−h)·b_{k−1,M+N−4,M}', () => {
    const formula = maskFormula({ family: 'pitolli', h: 0.25, N: 2, M: 3 });
    expect(formula.name).toBe('Pitolli (25)');
    expect(formula.general.map(mathText)).toEqual(['a_k=h·b_(k,N,M)', '+(1−h)·b_(k−1,M+N−4,M)']);
    expect(formula.instance.map(mathText)).toEqual(['a_k=0.25·b_(k,2,3)+0.75·b_(k−1,1,3)']);
  });

  it('maskFormula(pitolli) reads a_k = b_{k,N,M} at h = 1 and writes a negative 1 − h as a minus', () => {
    expect(instanceText({ family: 'pitolli', h: 1, N: 4, M: 2 })).toEqual(['a_k=b_(k,4,2)']);
    expect(instanceText({ family: 'pitolli', h: 0, N: 2, M: 2 })).toEqual(['a_k=b_(k−1,0,2)']);
    expect(instanceText({ family: 'pitolli', h: 1.5, N: 2, M: 3 })).toEqual(['a_k=1.5·b_(k,2,3)−0.5·b_(k−1,1,3)']);
    expect(instanceText({ family: 'pitolli', h: -0.5, N: 3, M: 2 })).toEqual(['a_k=−0.5·b_(k,3,2)+1.5·b_(k−1,1,2)']);
  });

  it('the Pitolli formula with N = 2, M = 2, h = 0 evaluates to the box on [1, 2], [0, 1, 1, 0] (docs/math.md)', () => {
    const right = rightSide(maskFormula({ family: 'pitolli', h: 0, N: 2, M: 2 }).instance[0]!);
    expect([0, 1, 2, 3].map((k) => evaluate(right, { k, b: bspline }))).toEqual([0, 1, 1, 0]);
  });

  it('the Pitolli formula evaluates to h·b_k + (1 − h)·b_{k−1} at every k, for slider values of h', () => {
    fc.assert(
      fc.property(fc.integer({ min: -50, max: 200 }), fc.integer({ min: 2, max: 8 }), fc.constantFrom(2, 3), (hundredths, N, M) => {
        const h = hundredths / 100;
        const right = rightSide(maskFormula({ family: 'pitolli', h, N, M }).instance[0]!);
        for (let k = 0; k <= (M - 1) * (N + 1); k++) {
          const expected = h * bspline([k, N, M]) + (1 - h) * bspline([k - 1, M + N - 4, M]);
          expect(evaluate(right, { k, b: bspline })).toBeCloseTo(expected, 12);
        }
      }),
      { numRuns: 60 },
    );
  });
});

describe('maskFormula for the B-spline (13)', () => {
  it('maskFormula(bspline) writes Σ b_{k,N,M} z^k = 1/M^N (1 + z + … + z^(M−1))^(N+1) with N and M put in', () => {
    expect(maskFormula({ family: 'bspline', N: 3, M: 2 }).instance.map(mathText)).toEqual(['∑_kb_(k,3,2)z^k=1/2^3(1+z)^4']);
    expect(instanceText({ family: 'bspline', N: 2, M: 3 })).toEqual(['∑_kb_(k,2,3)z^k=1/3^2(1+z+z^2)^3']);
    expect(instanceText({ family: 'bspline', N: 1, M: 5 })).toEqual(['∑_kb_(k,1,5)z^k=1/5^1(1+z+…+z^4)^2']);
    expect(instanceText({ family: 'bspline', N: 0, M: 2 })).toEqual(['∑_kb_(k,0,2)z^k=(1+z)']);
  });

  it('writes the general B-spline formula on two lines, so that the exponent N + 1 is never cut off', () => {
    expect(maskFormula({ family: 'bspline', N: 3, M: 2 }).general.map(mathText)).toEqual(['∑_kb_(k,N,M)z^k=1/M^N', '·(1+z+…+z^(M−1))^(N+1)']);
  });

  it("the B-spline symbol's right side for Chaikin (N = 2, M = 2) is (1 + 3z + 3z² + z³)/4 at any z", () => {
    const right = rightSide(maskFormula({ family: 'bspline', N: 2, M: 2 }).instance[0]!);
    fc.assert(
      fc.property(fc.double({ min: -3, max: 3, noNaN: true }), (z) => {
        expect(evaluate(right, { z })).toBeCloseTo((1 + 3 * z + 3 * z ** 2 + z ** 3) / 4, 10);
      }),
    );
  });
});

describe('maskFormula for GPP (16) and (20)', () => {
  it('maskFormula(gpp m = 3, h = 4) shows 2^−4 [C(4, j) + 4(2^1 − 1) C(2, j − 1)], which is [1, 8, 14, 8, 1]/16', () => {
    const formula = maskFormula({ family: 'gpp', m: 3, h: 4 });
    expect(formula.name).toBe('GPP (16)');
    expect(formula.instance.map(mathText)).toEqual(['a_j=2^(−4)[C(4,j)+4(2^1−1)C(2,j−1)]']);
    const right = rightSide(formula.instance[0]!);
    expect([0, 1, 2, 3, 4].map((j) => evaluate(right, { j }) * 16)).toEqual([1, 8, 14, 8, 1]);
  });

  it('maskFormula(gpp m, h, l) is (20) on two lines and equals the B-spline (1 + z)⁵/16 at m = 4, h = 4, l = 2', () => {
    const formula = maskFormula({ family: 'gpp', m: 4, h: 4, l: 2 });
    expect(formula.name).toBe('GPP (20)');
    expect(formula.instance).toHaveLength(2);
    expect(formula.general.map(mathText)).toEqual([
      'a_i=2^(−h)[C(m+1,i)+(2^l−4)C(m−1,i−1)',
      '+(2^(−m+4+h)−2^(l+2))C(m−3,i−2)]',
    ]);
    const right = rightSide(joinLines(formula.instance));
    // h = m, l = 2 is the B-spline (docs/math.md): (1 + z)^(m+1) / 2^m.
    expect([0, 1, 2, 3, 4, 5].map((i) => evaluate(right, { i }) * 16)).toEqual([1, 5, 10, 10, 5, 1]);
  });
});

describe('linearCombination', () => {
  it('linearCombination leaves out zero terms and writes 0 when every term is zero', () => {
    expect(mathText(row(...linearCombination([[0, mi('x')], [2, mi('y')]])))).toBe('2·y');
    expect(mathText(row(...linearCombination([[0, mi('x')]])))).toBe('0');
    expect(mathText(row(...linearCombination([[-1, mi('x')], [-1, mi('y')]])))).toBe('−x−y');
  });
});
