import { customMask, message, verdictOf } from '../core/index';
import { t } from '../i18n/catalog';
import { mi, mn, mo, num, row, sub, type MathNode } from './mathTree';
import { real } from './paramSpecs';
import type { Family, Verdict } from './types';

/**
 * The Dyn–Levin–Gregory four-point interpolatory scheme (1987), M = 2, tension w:
 * P_(2i+1) = (1/2 + w)(P_i + P_(i+1)) − w (P_(i−1) + P_(i+2)), P_(2i) = P_i; the mask is (−w, 0, 1/2 + w, 1, 1/2 + w, 0, −w).
 * Dyn, Gregory and Levin proved the limit C¹ for 0 < w < (√5 − 1)/8; Hechler, Mößner and Reif extended it to w < 0.1927.
 */
export interface FourPointScheme {
  readonly family: 'fourpoint';
  readonly w: number;
}

export const fourpointScheme = (w: number): FourPointScheme => ({ family: 'fourpoint', w });

const DEFAULT_W = 1 / 16;

/** The mask for tension w; w = 1/16 is the one that reproduces cubics, with (1 + z)⁴ in its symbol, else (1 + z)². */
function mask(s: FourPointScheme) {
  const { w } = s;
  const built = customMask([-w, 0, 0.5 + w, 1, 0.5 + w, 0, -w], 2);
  return { ...built, known: { factors: w === DEFAULT_W ? 4 : 2 } };
}

/** No theorem of the papers covers a mask with zero (and, for w > 0, negative) coefficients; w = 0 is the hat function. */
function verdict(s: FourPointScheme): Verdict | null {
  if (s.w === 0) return null;
  return verdictOf(false, s.w > 0 ? message('reason.tp.fourpointNegative', { w: -s.w }) : message('reason.tp.fourpoint'));
}

function formula(s: FourPointScheme) {
  const half = (value: MathNode): MathNode => row(mn('1/2'), mo('+'), value);
  const line = (w: MathNode, halfW: MathNode): MathNode => row(
    sub(mi('a'), mn('0…6')), mo('='),
    mo('('), row(mo('−'), w), mo(','), mn('0'), mo(','), halfW, mo(','), mn('1'), mo(','), halfW, mo(','), mn('0'), mo(','), row(mo('−'), w), mo(')'),
  );
  const value = num(s.w);
  return {
    name: t('schemes.formula.fourpoint'),
    general: [line(mi('w'), half(mi('w')))],
    instance: [line(s.w < 0 ? row(mo('('), value, mo(')')) : value, num(0.5 + s.w))],
  };
}

export const fourpoint: Family<FourPointScheme> = {
  id: 'fourpoint',
  fields: [{ name: 'w', kind: 'number', hint: 'schemes.hint.fourpointW' }],
  choices: [{
    id: 'fourpoint',
    label: () => t('schemes.fourpoint'),
    owns: () => true,
    fallback: fourpointScheme(DEFAULT_W),
    start: () => fourpointScheme(DEFAULT_W),
  }],
  // A step of 1/320 puts −1/16, 1/32, 1/16, 1/10, 0.2 and 1/4 on the slider.
  params: () => [real('w', -1 / 16, 1 / 4, 1 / 320, t('schemes.note.fourpointW'))],
  mask,
  label: () => t('schemes.fourpoint'),
  formula,
  verdict,
  sweep: { param: 'w', defaults: () => [0, 1 / 32, 1 / 16, 1 / 10], isBSpline: (_s, w) => w === 0 },
  traits: () => ({ dilation: 2 }),
  twins: () => [],
  // The cubic B-spline: the approximating scheme whose polynomial precision the four-point scheme shares at w = 1/16.
  compareWith: () => ({ family: 'bspline', N: 3, M: 2 }),
};
