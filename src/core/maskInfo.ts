import { boxFactorization, divideByBox } from './internal/polynomial';
import { refinableSamples } from './refinable';
import { regularity } from './internal/regularity';
import { MAX_ROOT_DEGREE, polynomialRoots } from './internal/roots';
import { checkMask, isSymmetric, phaseSums, satisfiesSumRule, supportInterval, supportLength } from './support';
import { totalPositivity } from './internal/totalPositivity';
import type { Mask, MaskInfo } from './types';

/**
 * What the symbol Σ a_k z^k says about φ and S f: the sum rule, the support, the count c of factors
 * (1 + z + … + z^(M−1)), the remaining factor q and its roots, convergence and smoothness from the
 * difference schemes (regularity.ts), and whether a paper proves total positivity.
 * A family's count c comes from its symbol's closed form; a bare mask's from a numerical test with
 * relative tolerance 1e-9, which very high powers can fool.
 */
export function maskInfo(given: Mask): MaskInfo {
  const mask = checkMask(given);
  const a = mask.coefficients;
  const M = mask.dilation;
  const symmetric = isSymmetric(mask);
  const sumRule = satisfiesSumRule(a, M);
  const sums = phaseSums(a, M);
  const { factors, remainder } = factorize(mask);
  // The roots of a very long remainder are not computed (Aberth costs O(degree²) per sweep).
  const roots = remainder.length - 1 <= MAX_ROOT_DEGREE ? polynomialRoots(remainder) : [];
  const reproductionDegree = factors >= 2 && symmetric ? 1 : 0;
  const tp = totalPositivity(mask, symmetric, roots);
  return {
    sum: a.reduce((s, v) => s + v, 0),
    phaseSums: sums,
    sumRule,
    symmetric,
    positive: a.every((v) => v > 0),
    support: supportInterval(mask),
    supportLength: supportLength(mask),
    factors,
    ...regularity(mask, { remainder, factors, sumRule, phaseSums: sums }, (level) => refinableSamples(mask, level).y),
    polynomialDegree: factors - 1,
    reproductionDegree,
    shapePreserving: reproductionDegree >= 1 && tp.proven,
    remainder,
    roots,
    totalPositivity: tp,
  };
}

/**
 * Whether the mask has a limit to draw: the scheme converges, or φ is bounded with jumps (the box, drawn in
 * pieces). Otherwise (φ unbounded, the sum rule broken, or undecided) exact φ and limit points are values of
 * nothing, and only the mask and its cascade may be shown.
 */
export function limitExists(info: Pick<MaskInfo, 'converges' | 'continuity'>): boolean {
  return info.converges === true || info.continuity === 'discontinuous';
}

/** Divides out the factors (1 + z + … + z^(M−1)): as many as the constructor knows the symbol has, else as many as the numerical test finds. */
function factorize(mask: Mask): { factors: number; remainder: Float64Array } {
  const a = mask.coefficients;
  const M = mask.dilation;
  const factors = mask.known?.factors ?? -1;
  // A count that does not fit the coefficients cannot be this mask's: fall back to the test.
  if (factors < 0 || factors * (M - 1) > a.length - 1) return boxFactorization(a, M);
  let remainder: Float64Array = Float64Array.from(a);
  for (let c = 0; c < factors; c++) remainder = divideByBox(remainder, M);
  return { factors, remainder };
}
