import { isSymmetric } from '../support';
import { aboveGpp4Bound } from './gppBound';
import { boxFactorization } from './polynomial';
import { MAX_ROOT_DEGREE, polynomialRoots } from './roots';
import { numberText } from './numberText';
import type { Complex, Mask, MaskInfo, MaskSource } from '../types';

type Verdict = MaskInfo['totalPositivity'];

/** Whether a paper proves φ totally positive: by the family's proven parameter range, else from the symbol. */
export function totalPositivity(mask: Mask, symmetric: boolean, roots: readonly Complex[]): Verdict {
  return mask.source && mask.source.family !== 'custom' ? sourceVerdict(mask.source) : symbolVerdict(mask, symmetric, roots);
}

/** The papers' theorems, by family and parameter range. */
function sourceVerdict(source: Exclude<MaskSource, { family: 'custom' }>): Verdict {
  switch (source.family) {
    case 'bspline':
      return { proven: true, reason: 'cardinal B-splines are totally positive.' };
    case 'pitolli':
      return pitolliVerdict(source.h, source.M);
    case 'gpp':
      return source.l === undefined ? gpp2Verdict(source.m, source.h) : gpp4Verdict(source.m, source.h, source.l);
  }
}

function pitolliVerdict(h: number, M: number): Verdict {
  if (h >= 0 && h <= 1) {
    return { proven: true, reason: `0 ≤ h = ${numberText(h)} ≤ 1: the first paper proves φ totally positive (its refs. [10], [12]).` };
  }
  if (M === 2 && h > 0 && h < 2) {
    return {
      proven: true,
      reason: `h = ${numberText(h)} is in 0 < h < 2: this mask is GPP (m, h′) with m = N and h′ = N − log2 ${numberText(h)}, whose symbol is Hurwitz (second paper).`,
    };
  }
  if (M === 2) {
    return {
      proven: false,
      reason: `h = ${numberText(h)} is outside [0, 2), the range the papers prove for M = 2 ([0, 1] in the first, 0 < h < 2 through GPP (m, h)).`,
    };
  }
  return { proven: false, reason: `h = ${numberText(h)} is outside [0, 1], the range the first paper proves for M = ${M}.` };
}

function gpp2Verdict(m: number, h: number): Verdict {
  if (h > m - 1) return { proven: true, reason: `h = ${numberText(h)} > m − 1 = ${m - 1}: the symbol (17) is Hurwitz (second paper).` };
  return { proven: false, reason: `h = ${numberText(h)} is outside h > m − 1 = ${m - 1}, the range where the second paper proves the symbol (17) Hurwitz.` };
}

function gpp4Verdict(m: number, h: number, l: number): Verdict {
  const bound = m - 2 + Math.log2(1 + 2 ** (l - 1));
  const range = `m > 3 and h > m − 2 + log2(1 + 2^(l−1)) = ${Number(bound.toPrecision(6))}`;
  if (m > 3 && aboveGpp4Bound(m, h, l)) return { proven: true, reason: `${range}: the symbol (19) is Hurwitz (second paper).` };
  return { proven: false, reason: `m = ${m}, h = ${numberText(h)} is outside ${range}, the range the second paper proves.` };
}

/** Without a family: the second paper's §1 theorem, M = 2 with a Hurwitz symbol and a symmetric, positive mask. */
function symbolVerdict(mask: Mask, symmetric: boolean, roots: readonly Complex[]): Verdict {
  // A symbol c·z^j (1 + z + … + z^(M−1))^r with nothing left over is a shifted B-spline's, for any M.
  if (roots.every((z) => z.re === 0 && z.im === 0) && mask.coefficients.some((v) => v !== 0)) {
    return { proven: true, reason: 'the symbol is a power of 1 + z + … + z^(M−1): φ is a (shifted) cardinal B-spline, which is totally positive.' };
  }
  const positive = mask.coefficients.every((v) => v > 0);
  // Conservative: a root within rounding of the imaginary axis does not count as Hurwitz.
  const hurwitz = roots.every((z) => z.re < -1e-9 * Math.max(1, Math.hypot(z.re, z.im)));
  if (mask.dilation === 2 && hurwitz && symmetric && positive) {
    return { proven: true, reason: 'M = 2, the mask is symmetric and positive and its symbol is Hurwitz (second paper, §1).' };
  }
  return { proven: false, reason: 'no theorem covers this mask: the papers prove it only for M = 2 with a Hurwitz symbol and a symmetric, positive mask.' };
}

/** The verdict for a mask alone: its family's theorem, or for a mask without one the symbol test (roots computed here). */
export function totalPositivityOf(mask: Mask): Verdict {
  if (mask.source && mask.source.family !== 'custom') return totalPositivity(mask, isSymmetric(mask), []);
  const { remainder } = boxFactorization(mask.coefficients, mask.dilation);
  if (remainder.length - 1 > MAX_ROOT_DEGREE) return { proven: false, reason: 'its symbol is too long to test.' };
  return totalPositivity(mask, isSymmetric(mask), polynomialRoots(remainder));
}
