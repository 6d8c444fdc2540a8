import { customMask, type Mask } from '../core/index';
import { t } from '../i18n/catalog';
import { fractionText, toFraction } from '../text/fraction';
import { formatNumber } from '../text/number';
import { list, mi, mn, mo, row, sub, type MathNode } from './mathTree';
import { whole } from './paramSpecs';
import type { Family, MaskFormula, SchemeBase } from './types';

/** Any mask a_0 … a_K with dilation M, checked by the core's customMask. */
export interface CustomScheme {
  readonly family: 'custom';
  readonly M: number;
  readonly a: readonly number[];
}

export const customScheme = (M: number, a: readonly number[]): CustomScheme => ({ family: 'custom', M, a });
export const isCustom = (scheme: SchemeBase): scheme is CustomScheme => scheme.family === 'custom';

/** The Dyn–Levin–Gregory four-point mask at w = 1/16, where a custom mask starts when nothing carries over. */
export const FOUR_POINT_SIXTEENTH: readonly number[] = [-1, 0, 9, 16, 9, 0, -1].map((v) => v / 16);

/** The custom scheme with the same mask as `current` (itself if it is one): a family's mask as a starting point. */
export function customOf(current: SchemeBase, mask: () => Mask): CustomScheme {
  if (isCustom(current)) return current;
  const m = mask();
  return customScheme(m.dilation, Array.from(m.coefficients));
}

/** Coefficients shown before the list is cut short with an ellipsis. */
const SHOWN = 16;

/** The refinement equation, and the typed coefficients as a list (fractions where exact). */
function formula(scheme: CustomScheme): MaskFormula {
  const general = row(
    mi('φ'), mo('('), mi('x'), mo(')'), mo('='),
    sub(mo('∑'), mi('k')), sub(mi('a'), mi('k')), mi('φ'), mo('('), mi('M'), mi('x'), mo('−'), mi('k'), mo(')'),
  );
  const values: MathNode[] = scheme.a.slice(0, SHOWN).map((v) => {
    const fraction = toFraction(v);
    return mn(fraction ? fractionText(fraction) : formatNumber(v, 6));
  });
  if (scheme.a.length > SHOWN) values.push(mo('…'));
  const K = scheme.a.length - 1;
  const instance = row(
    row(sub(mi('a'), mn('0')), mo(','), mo('…'), mo(','), sub(mi('a'), mn(String(K)))), mo('='), mo('('), list(...values), mo(')'),
    mo(','), mi('M'), mo('='), mn(String(scheme.M)),
  );
  return { name: t('schemes.formula.custom', { count: scheme.a.length, M: scheme.M }), general: [general], instance: [instance] };
}

export const custom: Family<CustomScheme> = {
  id: 'custom',
  fields: [
    { name: 'M', kind: 'number', hint: 'schemes.hint.customM' },
    { name: 'a', kind: 'numbers', hint: 'schemes.hint.customA' },
  ],
  choices: [{
    id: 'custom',
    label: () => t('schemes.custom'),
    owns: () => true,
    fallback: customScheme(2, FOUR_POINT_SIXTEENTH),
    // A custom mask starts from the current scheme's mask.
    start: (_from, current, mask) => customOf(current, mask),
  }],
  params: () => [whole('M', 2, 5, t('controls.note.customM'))],
  mask: (s) => customMask(s.a, s.M),
  label: () => t('schemes.custom'),
  formula,
  // No family theorem: the core's symbol test decides.
  verdict: () => null,
  sweep: null,
  traits: (s) => ({ dilation: s.M }),
  twins: () => [],
  // A mask of one's own beside the quadratic B-spline of the same dilation, the papers' reference curve.
  compareWith: (s) => ({ family: 'bspline', N: 2, M: Math.min(5, Math.max(2, s.M)) }),
};
