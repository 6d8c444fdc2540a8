import { CHOICES, familyOf } from '../../schemes/index';
import { schemeParameters } from '../../state/params';
import type { Scheme, SchemeChoice } from '../../state/types';
import { localNumber, numberList } from './localNumber';

/** The Scheme selector's options, in the order they are offered. */
export const schemeChoices = (): readonly { readonly value: SchemeChoice; readonly label: string }[] =>
  CHOICES.map((choice) => ({ value: choice.id, label: choice.label() }));

/** The family's name as the papers call it. */
export function schemeName(scheme: Scheme): string {
  return familyOf(scheme).label(scheme);
}

/** The scheme's parameters as "h = 0.5, N = 3, M = 2", in the papers' order. */
export function schemeParamsText(scheme: Scheme): string {
  return numberList(schemeParameters(scheme).map(([name, value]) => `${name} = ${localNumber(value)}`));
}
