import type { Scheme } from '../../state/types';
import { fractionText, toFraction } from '../format/fraction';
import { formatNumber } from '../format/number';
import { list, mi, mn, mo, row, sub, type MathNode } from './mathTree';
import { t } from '../../i18n/catalog';

type Custom = Extract<Scheme, { family: 'custom' }>;

/** Coefficients shown before the list is cut short with an ellipsis. */
const SHOWN = 16;

/** A custom mask's formula: the refinement equation, and the typed coefficients as a list (fractions where exact). */
export function customFormula(scheme: Custom): { name: string; general: MathNode[]; instance: MathNode[] } {
  const general = row(
    mi('φ'), mo('('), mi('x'), mo(')'), mo('='),
    sub(mo('∑'), mi('k')), sub(mi('a'), mi('k')), mi('φ'), mo('('), mi('M'), mi('x'), mo('−'), mi('k'), mo(')'),
  );
  const values = scheme.a.slice(0, SHOWN).map((v) => {
    const fraction = toFraction(v);
    return mn(fraction ? fractionText(fraction) : formatNumber(v, 6));
  });
  if (scheme.a.length > SHOWN) values.push(mo('…'));
  const K = scheme.a.length - 1;
  const instance = row(
    row(sub(mi('a'), mn('0')), mo(','), mo('…'), mo(','), sub(mi('a'), mn(String(K)))), mo('='), mo('('), list(...values), mo(')'),
    mo(','), mi('M'), mo('='), mn(String(scheme.M)),
  );
  return { name: t('properties.customName', { count: scheme.a.length, M: String(scheme.M) }), general: [general], instance: [instance] };
}
