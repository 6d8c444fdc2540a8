import { boxFactorization, divideByBox, nonzeroRange } from './internal/polynomial';
import { polynomialRoots } from './internal/roots';
import { checkMask, isSymmetric, supportLength } from './support';
import { totalPositivity } from './internal/totalPositivity';
import type { Mask, MaskInfo, MaskSource } from './types';

/**
 * What the symbol Σ a_k z^k says about φ and S f: its count c of factors (1 + z + … + z^(M−1)),
 * the remaining factor q and its roots, and whether a paper proves total positivity.
 * A family's count c comes from its symbol's closed form; a bare mask's from a numerical test with
 * relative tolerance 1e-9, which very high powers can fool. The smoothness C^r is a prediction from c
 * (the papers' C^(N+M−4) and C^(m−k), (15) of the second paper), not a proof for arbitrary masks.
 */
export function maskInfo(mask: Mask): MaskInfo {
  checkMask(mask);
  const a = mask.coefficients;
  const M = mask.dilation;
  const support = supportLength(mask);
  const symmetric = isSymmetric(mask);
  const { factors, remainder } = factorize(mask);
  const roots = polynomialRoots(remainder);
  const { low, high } = nonzeroRange(a);
  // Dividing by monic factors with unit constant term keeps q's lowest and highest powers exactly known.
  const monomial = high - factors * (M - 1) === low;
  const reproductionDegree = factors >= 2 && symmetric ? 1 : 0;
  return {
    sum: a.reduce((s, v) => s + v, 0),
    symmetric,
    positive: a.every((v) => v > 0),
    support,
    factors,
    smoothness: Math.max(-1, monomial ? factors - 2 : factors - 1),
    polynomialDegree: factors - 1,
    reproductionDegree,
    shapePreserving: reproductionDegree >= 1,
    remainder,
    roots,
    totalPositivity: totalPositivity(mask, symmetric, roots),
  };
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
    case 'gpp':
      if (source.l === undefined) return source.m - 1 + (source.h === source.m ? 2 : 0);
      if (source.h !== source.m + source.l - 2) return source.m - 3;
      return source.m - 3 + (source.l === 2 ? 4 : 2);
  }
}
