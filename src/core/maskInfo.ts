import { boxFactorization, divideByBox } from './internal/polynomial';
import { regularity } from './internal/regularity';
import { MAX_ROOT_DEGREE, polynomialRoots } from './internal/roots';
import { checkMask, isSymmetric, phaseSums, satisfiesSumRule, supportInterval, supportLength } from './support';
import { totalPositivity } from './internal/totalPositivity';
import type { Mask, MaskInfo, MaskSource } from './types';

/**
 * What the symbol Σ a_k z^k says about φ and S f: the sum rule, the support, the count c of factors
 * (1 + z + … + z^(M−1)), the remaining factor q and its roots, convergence and smoothness from the
 * difference schemes (regularity.ts), and whether a paper proves total positivity.
 * A family's count c comes from its symbol's closed form; a bare mask's from a numerical test with
 * relative tolerance 1e-9, which very high powers can fool.
 */
export function maskInfo(mask: Mask): MaskInfo {
  checkMask(mask);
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
    ...regularity(mask, { remainder, factors, sumRule, phaseSums: sums }),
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

/** Divides out the factors (1 + z + … + z^(M−1)): as many as the family's symbol has, else as many as the numerical test finds. */
function factorize(mask: Mask): { factors: number; remainder: Float64Array } {
  const a = mask.coefficients;
  const M = mask.dilation;
  const factors = mask.source ? familyFactors(mask.source) : -1;
  // A source that does not fit the coefficients cannot be the mask's family: fall back to the test.
  if (factors < 0 || factors * (M - 1) > a.length - 1) return boxFactorization(a, M);
  let remainder: Float64Array = Float64Array.from(a);
  for (let c = 0; c < factors; c++) remainder = divideByBox(remainder, M);
  return { factors, remainder };
}

/**
 * The exact number of factors (1 + z + … + z^(M−1)). Pitolli (25) is M^−N box^(N+M−3) (h·box^(4−M) + M^(4−M) (1−h) z)
 * up to a power; GPP (17) is 2^−h (1+z)^(m−1) (z² + (2^(h−m+2) − 2) z + 1), whose quadratic is (1+z)² at h = m;
 * GPP (19) has (1+z)^(m−3) times a quartic that gains (1+z)² at h = m + l − 2 and (1+z)⁴ when also l = 2.
 */
export function familyFactors(source: MaskSource): number {
  switch (source.family) {
    case 'bspline':
      return source.N + 1;
    case 'pitolli':
      return source.N + source.M - 3 + (source.h === 1 ? 4 - source.M : 0);
    case 'custom':
      return -1;
    case 'gpp':
      if (source.l === undefined) return source.m - 1 + (source.h === source.m ? 2 : 0);
      if (source.h !== source.m + source.l - 2) return source.m - 3;
      return source.m - 3 + (source.l === 2 ? 4 : 2);
  }
}
