import { bsplineMask, message, verdictOf } from '../core/index';
import { t } from '../i18n/catalog';
import { frac, mi, mn, mo, offset, row, sup, type MathNode } from './mathTree';
import { b, boxSum, eq, power, symbolSum } from './formulaParts';
import { whole } from './paramSpecs';
import type { Family } from './types';

/** The cardinal B-spline of degree N and dilation M, (13). */
export interface BsplineScheme {
  readonly family: 'bspline';
  readonly N: number;
  readonly M: number;
}

export const bsplineScheme = (N: number, M: number): BsplineScheme => ({ family: 'bspline', N, M });

const clamp = (x: number, min: number, max: number): number => Math.min(max, Math.max(min, x));

/** Two lines, broken after the scale: in one, the exponent N + 1 ran past the side column's edge. */
function general(): MathNode[] {
  const box = row(mn('1'), mo('+'), mi('z'), mo('+'), mo('…'), mo('+'), sup(mi('z'), offset('M', -1)));
  return [
    eq(symbolSum(b(mi('k'), mi('N'), mi('M'))), frac(mn('1'), sup(mi('M'), mi('N')))),
    row(mo('·'), sup(row(mo('('), box, mo(')')), offset('N', 1))),
  ];
}

function instance(N: number, M: number): MathNode {
  const scale = N === 0 ? [] : [frac(mn('1'), sup(mn(String(M)), mn(String(N))))];
  const box = power(row(mo('('), boxSum(M), mo(')')), mn(String(N + 1)), N + 1);
  return eq(symbolSum(b(mi('k'), mn(String(N)), mn(String(M)))), ...scale, box);
}

export const bspline: Family<BsplineScheme> = {
  id: 'bspline',
  fields: [{ name: 'N', kind: 'number' }, { name: 'M', kind: 'number' }],
  choices: [{
    id: 'bspline',
    label: () => t('schemes.bspline'),
    owns: () => true,
    fallback: bsplineScheme(3, 2),
    start: (from) => (from.degree === undefined ? bsplineScheme(3, 2) : bsplineScheme(clamp(from.degree, 0, 12), from.dilation)),
  }],
  params: () => [whole('N', 0, 12), whole('M', 2, 5)],
  mask: (s) => bsplineMask(s.N, s.M),
  label: () => t('schemes.bspline'),
  formula: (s) => ({ name: 'B-spline (13)', general: general(), instance: [instance(s.N, s.M)] }),
  verdict: () => verdictOf(true, message('reason.tp.bspline')),
  sweep: null,
  traits: (s) => ({ degree: s.N, dilation: s.M }),
  // h = 1 in Pitolli's family and h = m (with l absent or 2) in GPP's are this B-spline.
  twins: (s) => [
    { scheme: { family: 'pitolli', h: 1, N: s.N, M: s.M } },
    ...(s.M === 2 ? [{ scheme: { family: 'gpp', m: s.N, h: s.N } }, { scheme: { family: 'gpp', m: s.N, h: s.N, l: 2 } }] : []),
  ],
  // The Pitolli ripplet h = 0.5 of the same degree, the papers' pairing.
  compareWith: (s) => ({ family: 'pitolli', h: 0.5, N: clamp(s.N, 2, 12), M: s.M === 3 ? 3 : 2 }),
};
