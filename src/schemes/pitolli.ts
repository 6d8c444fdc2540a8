import { pitolliMask, pitolliVerdict } from '../core/index';
import { t } from '../i18n/catalog';
import { formatNumber } from '../text/number';
import { mi, mn, mo, offset, row, sub, type MathNode } from './mathTree';
import { b, eq, linearCombination } from './formulaParts';
import { real, whole } from './paramSpecs';

export { pitolliVerdict };
import type { Family } from './types';

/** Pitolli's h-family (25): a_k = h·b_{k,N,M} + (1−h)·b_{k−1,M+N−4,M}, M = 2 or 3. */
export interface PitolliScheme {
  readonly family: 'pitolli';
  readonly h: number;
  readonly N: number;
  readonly M: number;
}

export const pitolliScheme = (h: number, N: number, M: number): PitolliScheme => ({ family: 'pitolli', h, N, M });

/** The h of Figs. 4–6; h = 1 is the B-spline, drawn thin as the papers do. */
export const PITOLLI_SWEEP: readonly number[] = [0.75, 0.5, 0.25, 1];

const clamp = (x: number, min: number, max: number): number => Math.min(max, Math.max(min, x));

/** GPP's h = N − log₂ h_P for the dyadic Pitolli mask with 0 < h_P < 2 (the inverse of pitolliHOfGpp). */
export function gppHOfPitolli(N: number, hP: number): number {
  return N - Math.log2(hP);
}

// Two lines, as the other long formulas: with its subscripts at 12 px, one line overflows a 300 px column.
function general(): MathNode[] {
  return [
    eq(sub(mi('a'), mi('k')), mi('h'), mo('·'), b(mi('k'), mi('N'), mi('M'))),
    row(mo('+'), row(mo('('), mn('1'), mo('−'), mi('h'), mo(')')), mo('·'), b(offset('k', -1), row(mi('M'), mo('+'), mi('N'), mo('−'), mn('4')), mi('M'))),
  ];
}

function instance(h: number, N: number, M: number): MathNode {
  const terms = linearCombination([
    [h, b(mi('k'), mn(String(N)), mn(String(M)))],
    [1 - h, b(offset('k', -1), mn(String(M + N - 4)), mn(String(M)))],
  ]);
  return eq(sub(mi('a'), mi('k')), ...terms);
}

export const pitolli: Family<PitolliScheme> = {
  id: 'pitolli',
  fields: [{ name: 'h', kind: 'number' }, { name: 'N', kind: 'number' }, { name: 'M', kind: 'number' }],
  choices: [{
    id: 'pitolli',
    label: () => t('schemes.pitolli.choice'),
    owns: () => true,
    fallback: pitolliScheme(0.5, 2, 3),
    start: (from) => (from.degree === undefined ? pitolliScheme(0.5, 2, 3) : pitolliScheme(0.5, clamp(from.degree, 2, 12), from.dilation === 3 ? 3 : 2)),
  }],
  params: () => [
    real('h', -0.5, 2, 0.01, t('controls.note.pitolliH')),
    whole('N', 2, 12),
    whole('M', 2, 3, t('controls.note.pitolliM')),
  ],
  mask: (s) => pitolliMask(s.h, s.N, s.M),
  label: () => t('schemes.pitolli'),
  formula: (s) => ({ name: 'Pitolli (25)', general: general(), instance: [instance(s.h, s.N, s.M)] }),
  verdict: (s) => pitolliVerdict(s.h, s.M),
  sweep: { param: 'h', defaults: () => PITOLLI_SWEEP, isBSpline: (_s, h) => h === 1 },
  traits: (s) => ({ degree: s.N, dilation: s.M }),
  // GPP (m, h) is Pitolli N = m, M = 2, h_P = 2^(m−h); its Hurwitz range h > m − 1 is 0 < h_P < 2 (docs/math.md).
  twins: (s) => {
    if (s.M !== 2 || !(s.h > 0 && s.h < 2)) return [];
    const h = gppHOfPitolli(s.N, s.h);
    return [{ scheme: { family: 'gpp', m: s.N, h }, text: t('properties.twinGpp', { m: String(s.N), h: formatNumber(h) }) }];
  },
  compareWith: (s) => ({ family: 'bspline', N: s.N, M: s.M }),
};
