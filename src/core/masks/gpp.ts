import { checkFinite, checkInteger } from '../internal/limits';
import type { Mask } from '../types';
import { binomial } from '../internal/binomial';
import { exp2 } from '../internal/exp2';
import { aboveGpp4Bound } from '../internal/gppBound';
import { message, verdictOf } from '../message';

/**
 * Gori–Pezza–Pitolli dyadic masks.
 * gppMask(m, h) is (16), the k = 2 family: a_j = 2^−h [C(m+1,j) + 4(2^(h−m) − 1) C(m−1,j−1)], m ≥ 2, h > m−1.
 * gppMask(m, h, l) is (20), the k = 4 family, m ≥ 4, h > m − 2 + log2(1 + 2^(l−1)).
 * Factors: (17) is 2^−h (1+z)^(m−1) (z² + (2^(h−m+2) − 2) z + 1), whose quadratic is (1+z)² at h = m; (19) has
 * (1+z)^(m−3) times a quartic that gains (1+z)² at h = m + l − 2 and (1+z)⁴ when also l = 2.
 */
export function gppMask(m: number, h: number, l?: number): Mask {
  checkFinite(h, 'h');
  if (l === undefined) return gpp2(m, h);
  checkFinite(l, 'l');
  return gpp4(m, h, l);
}

function gpp2(m: number, h: number): Mask {
  checkInteger(m, 'm', 2, 1000);
  if (!(h > m - 1)) {
    throw new RangeError(`h must be greater than m − 1 = ${m - 1} for the GPP (m, h) mask (16), got ${h}.`);
  }
  // 2^−h·4(2^(h−m) − 1) multiplied out, so that large h loses no digits.
  const base = exp2(-h);
  const perturbation = exp2(2 - m) - exp2(2 - h);
  const coefficients = new Float64Array(m + 2);
  for (let j = 0; j <= m + 1; j++) {
    coefficients[j] = base * binomial(m + 1, j) + perturbation * binomial(m - 1, j - 1);
  }
  const totalPositivity = verdictOf(true, message('reason.tp.gpp2', { h, bound: m - 1 }));
  return { coefficients, dilation: 2, known: { factors: m - 1 + (h === m ? 2 : 0), totalPositivity } };
}

function gpp4(m: number, h: number, l: number): Mask {
  checkInteger(m, 'm', 4, 1000);
  if (!aboveGpp4Bound(m, h, l)) {
    const bound = m - 2 + Math.log2(1 + exp2(l - 1));
    throw new RangeError(
      `h must be greater than m − 2 + log2(1 + 2^(l−1)) = ${bound} for the GPP (m, h, l) mask (20), got ${h}.`,
    );
  }
  const base = exp2(-h);
  const second = exp2(l - h) - exp2(2 - h);
  const third = exp2(4 - m) - exp2(l + 2 - h);
  const coefficients = new Float64Array(m + 2);
  for (let i = 0; i <= m + 1; i++) {
    coefficients[i] = base * binomial(m + 1, i) + second * binomial(m - 1, i - 1) + third * binomial(m - 3, i - 2);
  }
  const bound = Number((m - 2 + Math.log2(1 + exp2(l - 1))).toPrecision(6));
  const totalPositivity = verdictOf(true, message('reason.tp.gpp4', { bound }));
  return { coefficients, dilation: 2, known: { factors: h !== m + l - 2 ? m - 3 : m - 3 + (l === 2 ? 4 : 2), totalPositivity } };
}
