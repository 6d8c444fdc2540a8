import type { Scheme, SchemeChoice } from '../../state/types';
import { t } from '../../i18n/catalog';
import { formatNumber } from './number';

/** The Scheme selector's options, in the order they are offered. */
export const SCHEME_CHOICES: readonly { readonly value: SchemeChoice; readonly label: string }[] = [
  { value: 'bspline', label: 'B-spline' },
  { value: 'pitolli', get label() { return t('controls.scheme.pitolli'); } },
  { value: 'gpp', label: 'GPP (m, h)' },
  { value: 'gpp-l', label: 'GPP (m, h, l)' },
  { value: 'custom', get label() { return t('controls.scheme.custom'); } },
];

/** The family's name as the papers call it. */
export function schemeName(scheme: Scheme): string {
  switch (scheme.family) {
    case 'bspline':
      return 'B-spline';
    case 'pitolli':
      return 'Pitolli';
    case 'gpp':
      return scheme.l === undefined ? 'GPP (m, h)' : 'GPP (m, h, l)';
    case 'custom':
      return t('controls.scheme.custom');
  }
}

/** The scheme's parameters as "h = 0.5, N = 3, M = 2", in the papers' order. */
export function schemeParamsText(scheme: Scheme): string {
  const pairs: [string, number][] = [];
  switch (scheme.family) {
    case 'bspline':
      pairs.push(['N', scheme.N], ['M', scheme.M]);
      break;
    case 'pitolli':
      pairs.push(['h', scheme.h], ['N', scheme.N], ['M', scheme.M]);
      break;
    case 'gpp':
      pairs.push(['m', scheme.m], ['h', scheme.h]);
      if (scheme.l !== undefined) pairs.push(['l', scheme.l]);
      break;
    case 'custom':
      pairs.push(['M', scheme.M]);
      break;
  }
  return pairs.map(([name, value]) => `${name} = ${formatNumber(value)}`).join(', ');
}
