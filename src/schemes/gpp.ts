import { aboveGpp4Bound, gppMask, message, verdictOf } from '../core/index';
import { num as localNum, t } from '../i18n/catalog';
import { formatNumber } from '../text/number';
import { binomial, mi, mn, mo, num, offset, row, sub } from './mathTree';
import { eq, two } from './formulaParts';
import { whole } from './paramSpecs';
import type { Adjusted, Family, ParamSpec, Verdict } from './types';

/** Gori–Pezza–Pitolli: (16), the k = 2 family, without l; (20), the k = 4 family, with l. */
export interface GppScheme {
  readonly family: 'gpp';
  readonly m: number;
  readonly h: number;
  readonly l?: number;
}

export const gppScheme = (m: number, h: number, l?: number): GppScheme => (l === undefined ? { family: 'gpp', m, h } : { family: 'gpp', m, h, l });

const clamp = (x: number, min: number, max: number): number => Math.min(max, Math.max(min, x));
const tidy = (x: number): number => Number(x.toPrecision(12));

/** Pitolli's h_P = 2^(m−h) for the GPP (m, h) mask (docs/math.md, "The two families are the same"). */
export function pitolliHOfGpp(m: number, h: number): number {
  return 2 ** (m - h);
}

/** The bound that GPP h must exceed: m − 1 for (16), m − 2 + log2(1 + 2^(l−1)) for (20). */
export function gppBound(m: number, l?: number): number {
  return l === undefined ? m - 1 : m - 2 + Math.log2(1 + 2 ** (l - 1));
}

/** The first multiple of 0.01 strictly above the GPP bound: the lowest h the slider offers. */
export function gppMinimumH(m: number, l?: number): number {
  const bound = gppBound(m, l);
  let h = (Math.floor(bound * 100 + 1e-9) + 1) / 100;
  if (!(h > bound)) h = (Math.round(h * 100) + 1) / 100;
  return h;
}

function gppH(m: number, l?: number): ParamSpec {
  const bound = gppBound(m, l);
  const note = l === undefined ? 'h > m − 1' : 'h > m − 2 + log2(1 + 2^(l−1))';
  return { name: 'h', min: gppMinimumH(m, l), max: Math.round((bound + 4) * 100) / 100, step: 0.01, integer: false, above: bound, note };
}

/** The second paper's theorems: the symbols (17) and (19) are Hurwitz above their bounds. */
export function gppVerdict(s: GppScheme): Verdict {
  const { m, h, l } = s;
  if (l === undefined) {
    return verdictOf(h > m - 1, message(h > m - 1 ? 'reason.tp.gpp2' : 'reason.tp.gpp2Outside', { h, bound: m - 1 }));
  }
  const bound = Number(gppBound(m, l).toPrecision(6));
  if (m > 3 && aboveGpp4Bound(m, h, l)) return verdictOf(true, message('reason.tp.gpp4', { bound }));
  return verdictOf(false, message('reason.tp.gpp4Outside', { m, h, bound }));
}

const gpp2General = () => eq(
  sub(mi('a'), mi('j')), two(row(mo('−'), mi('h'))), mo('['), binomial(offset('m', 1), mi('j')), mo('+'), mn('4'),
  row(mo('('), two(row(mi('h'), mo('−'), mi('m'))), mo('−'), mn('1'), mo(')')), binomial(offset('m', -1), offset('j', -1)), mo(']'),
);

const gpp2Instance = (m: number, h: number) => eq(
  sub(mi('a'), mi('j')), two(num(-h)), mo('['), binomial(mn(String(m + 1)), mi('j')), mo('+'), mn('4'),
  row(mo('('), two(num(h - m)), mo('−'), mn('1'), mo(')')), binomial(mn(String(m - 1)), offset('j', -1)), mo(']'),
);

const gpp4General = () => [
  eq(
    sub(mi('a'), mi('i')), two(row(mo('−'), mi('h'))), mo('['), binomial(offset('m', 1), mi('i')), mo('+'),
    row(mo('('), two(mi('l')), mo('−'), mn('4'), mo(')')), binomial(offset('m', -1), offset('i', -1)),
  ),
  row(
    mo('+'), row(mo('('), two(row(mo('−'), mi('m'), mo('+'), mn('4'), mo('+'), mi('h'))), mo('−'), two(offset('l', 2)), mo(')')),
    binomial(offset('m', -3), offset('i', -2)), mo(']'),
  ),
];

const gpp4Instance = (m: number, h: number, l: number) => [
  eq(
    sub(mi('a'), mi('i')), two(num(-h)), mo('['), binomial(mn(String(m + 1)), mi('i')), mo('+'),
    row(mo('('), two(num(l)), mo('−'), mn('4'), mo(')')), binomial(mn(String(m - 1)), offset('i', -1)),
  ),
  row(mo('+'), row(mo('('), two(num(4 + h - m)), mo('−'), two(num(l + 2)), mo(')')), binomial(mn(String(m - 3)), offset('i', -2)), mo(']')),
];

/** A number with every digit it has, as the page's language writes it. */
const num12 = (value: number): string => localNum(value, 12);

/** Changing m or l moves the bound on h: h is brought back into range, and the user told. */
function adjust(s: GppScheme, changed: string): Adjusted<GppScheme> {
  if (changed === 'h') return { scheme: s };
  const spec = gppH(s.m, s.l);
  if (s.h > spec.above! && s.h <= spec.max) return { scheme: s };
  const h = s.h > spec.max ? spec.max : gppMinimumH(s.m, s.l);
  const bound = s.l === undefined ? 'm − 1' : 'm − 2 + log2(1 + 2^(l−1))';
  const info = s.h > spec.max ? t('errors.gpp.lowered', { h: num12(h), m: s.m }) : t('errors.gpp.raised', { h: num12(h), bound, value: num12(Number(spec.above!.toPrecision(6))) });
  return { scheme: { ...s, h }, info };
}

const isGpp = (s: { readonly family: string }): s is GppScheme => s.family === 'gpp';

export const gpp: Family<GppScheme> = {
  id: 'gpp',
  fields: [{ name: 'm', kind: 'number' }, { name: 'h', kind: 'number' }, { name: 'l', kind: 'number', optional: true }],
  choices: [
    {
      id: 'gpp',
      label: () => t('schemes.gpp2'),
      owns: (s) => s.l === undefined,
      fallback: gppScheme(3, 3),
      start: (from, current) => {
        if (from.degree === undefined) return gppScheme(3, 3);
        const m = clamp(from.degree, 2, 10);
        return gppScheme(m, isGpp(current) && current.h > gppBound(m) ? current.h : m);
      },
    },
    {
      id: 'gpp-l',
      label: () => t('schemes.gpp4'),
      owns: (s) => s.l !== undefined,
      fallback: gppScheme(4, 4, 2),
      // h = m with l = 2 is the B-spline of degree m.
      start: (from, current) => {
        if (from.degree === undefined) return gppScheme(4, 4, 2);
        const m = clamp(from.degree, 4, 10);
        return gppScheme(m, isGpp(current) && current.h > gppBound(m, 2) ? current.h : m, 2);
      },
    },
  ],
  params: (s) => (s.l === undefined
    ? [whole('m', 2, 10), gppH(s.m)]
    : [whole('m', 4, 10), gppH(s.m, s.l), { name: 'l', min: -2, max: 6, step: 0.1, integer: false }]),
  mask: (s) => gppMask(s.m, s.h, s.l),
  label: (s) => t(s.l === undefined ? 'schemes.gpp2' : 'schemes.gpp4'),
  formula: (s) => (s.l === undefined
    ? { name: 'GPP (16)', general: [gpp2General()], instance: [gpp2Instance(s.m, s.h)] }
    : { name: 'GPP (20)', general: gpp4General(), instance: gpp4Instance(s.m, s.h, s.l) }),
  verdict: gppVerdict,
  sweep: {
    param: 'h',
    defaults: (s) => [0.25, 0.5, 1, 2].map((step) => Math.round((gppBound(s.m, s.l) + step) * 100) / 100),
    isBSpline: (s, h) => h === s.m && (s.l === undefined || s.l === 2),
  },
  traits: (s) => ({ degree: s.m, dilation: 2 }),
  // (16) is Pitolli N = m, M = 2, h_P = 2^(m−h) (docs/math.md, "The two families are the same").
  twins: (s) => {
    if (s.l !== undefined) return [];
    const hP = pitolliHOfGpp(s.m, s.h);
    return [{ scheme: { family: 'pitolli', h: tidy(hP), N: s.m, M: 2 }, text: t('properties.twinPitolli', { h: formatNumber(hP), N: String(s.m) }) }];
  },
  // GPP (m, h) with h = m (and l = 2) is the B-spline of degree m, dyadic.
  compareWith: (s) => ({ family: 'bspline', N: s.m, M: 2 }),
  adjust,
};
