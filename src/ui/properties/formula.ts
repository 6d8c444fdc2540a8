import type { Scheme } from '../../state/types';
import { customFormula } from './customFormula';
import { binomial, frac, list, mi, mn, mo, num, offset, row, sub, sup, type MathNode } from './mathTree';

/** A family's mask formula: the paper's equation with symbols, and the same with the current values put in. */
export interface MaskFormula {
  /** The equation's name and number in its paper, as "Pitolli (25)". */
  readonly name: string;
  /** The formula with symbols, one math line each (long ones are broken before a +). */
  readonly general: readonly MathNode[];
  /** The formula with the scheme's values substituted. */
  readonly instance: readonly MathNode[];
}

/** The mask formula of the scheme's family: B-spline (13), Pitolli (25), GPP (16) or GPP (20). */
export function maskFormula(scheme: Scheme): MaskFormula {
  switch (scheme.family) {
    case 'bspline':
      return { name: 'B-spline (13)', general: bsplineGeneral(), instance: [bsplineInstance(scheme.N, scheme.M)] };
    case 'pitolli':
      return { name: 'Pitolli (25)', general: pitolliGeneral(), instance: [pitolliInstance(scheme.h, scheme.N, scheme.M)] };
    case 'gpp':
      if (scheme.l === undefined) {
        return { name: 'GPP (16)', general: [gpp2General()], instance: [gpp2Instance(scheme.m, scheme.h)] };
      }
      return { name: 'GPP (20)', general: gpp4General(), instance: gpp4Instance(scheme.m, scheme.h, scheme.l) };
    case 'custom':
      return customFormula(scheme);
  }
}

/** 1 + z + … + z^(M−1) with M put in: 1 + z for M = 2, 1 + z + z² for M = 3, else with an ellipsis. */
export function boxSum(M: number): MathNode {
  const terms: MathNode[] = [mn('1'), mo('+'), mi('z')];
  if (M === 3) terms.push(mo('+'), sup(mi('z'), mn('2')));
  if (M >= 4) terms.push(mo('+'), mo('…'), mo('+'), sup(mi('z'), mn(String(M - 1))));
  return row(...terms);
}

const b = (...indices: MathNode[]): MathNode => sub(mi('b'), list(...indices));
const eq = (left: MathNode, ...right: MathNode[]): MathNode => row(left, mo('='), ...right);
const power = (base: MathNode, exponent: MathNode, p: number): MathNode => (p === 1 ? base : sup(base, exponent));
const symbolSum = (coefficient: MathNode): MathNode => row(sub(mo('∑'), mi('k')), coefficient, sup(mi('z'), mi('k')));
const two = (exponent: MathNode): MathNode => sup(mn('2'), exponent);

/** Two lines, broken after the scale: in one, the exponent N + 1 ran past the side column's edge. */
function bsplineGeneral(): MathNode[] {
  const box = row(mn('1'), mo('+'), mi('z'), mo('+'), mo('…'), mo('+'), sup(mi('z'), offset('M', -1)));
  return [
    eq(symbolSum(b(mi('k'), mi('N'), mi('M'))), frac(mn('1'), sup(mi('M'), mi('N')))),
    row(mo('·'), sup(row(mo('('), box, mo(')')), offset('N', 1))),
  ];
}

function bsplineInstance(N: number, M: number): MathNode {
  const scale = N === 0 ? [] : [frac(mn('1'), sup(mn(String(M)), mn(String(N))))];
  const box = power(row(mo('('), boxSum(M), mo(')')), mn(String(N + 1)), N + 1);
  return eq(symbolSum(b(mi('k'), mn(String(N)), mn(String(M)))), ...scale, box);
}

// Two lines, as the other long formulas: with its subscripts at 12 px, one line overflows a 300 px column.
function pitolliGeneral(): MathNode[] {
  return [
    eq(sub(mi('a'), mi('k')), mi('h'), mo('·'), b(mi('k'), mi('N'), mi('M'))),
    row(mo('+'), row(mo('('), mn('1'), mo('−'), mi('h'), mo(')')), mo('·'), b(offset('k', -1), row(mi('M'), mo('+'), mi('N'), mo('−'), mn('4')), mi('M'))),
  ];
}

function pitolliInstance(h: number, N: number, M: number): MathNode {
  const terms = linearCombination([
    [h, b(mi('k'), mn(String(N)), mn(String(M)))],
    [1 - h, b(offset('k', -1), mn(String(M + N - 4)), mn(String(M)))],
  ]);
  return eq(sub(mi('a'), mi('k')), ...terms);
}

/**
 * Σ c_i·x_i with each sign written as the operator between terms; a zero term is left out and a
 * coefficient 1 is not written, so that h = 1 reads a_k = b_{k,N,M}, the B-spline.
 */
export function linearCombination(terms: readonly (readonly [number, MathNode])[]): MathNode[] {
  const out: MathNode[] = [];
  for (const [c, x] of terms) {
    if (c === 0) continue;
    if (out.length > 0) out.push(mo(c < 0 ? '−' : '+'));
    else if (c < 0) out.push(mo('−'));
    if (Math.abs(c) !== 1) out.push(num(Math.abs(c)), mo('·'));
    out.push(x);
  }
  return out.length > 0 ? out : [mn('0')];
}

function gpp2General(): MathNode {
  return eq(
    sub(mi('a'), mi('j')),
    two(row(mo('−'), mi('h'))),
    mo('['),
    binomial(offset('m', 1), mi('j')),
    mo('+'),
    mn('4'),
    row(mo('('), two(row(mi('h'), mo('−'), mi('m'))), mo('−'), mn('1'), mo(')')),
    binomial(offset('m', -1), offset('j', -1)),
    mo(']'),
  );
}

function gpp2Instance(m: number, h: number): MathNode {
  return eq(
    sub(mi('a'), mi('j')),
    two(num(-h)),
    mo('['),
    binomial(mn(String(m + 1)), mi('j')),
    mo('+'),
    mn('4'),
    row(mo('('), two(num(h - m)), mo('−'), mn('1'), mo(')')),
    binomial(mn(String(m - 1)), offset('j', -1)),
    mo(']'),
  );
}

function gpp4General(): MathNode[] {
  return [
    eq(
      sub(mi('a'), mi('i')),
      two(row(mo('−'), mi('h'))),
      mo('['),
      binomial(offset('m', 1), mi('i')),
      mo('+'),
      row(mo('('), two(mi('l')), mo('−'), mn('4'), mo(')')),
      binomial(offset('m', -1), offset('i', -1)),
    ),
    row(
      mo('+'),
      row(mo('('), two(row(mo('−'), mi('m'), mo('+'), mn('4'), mo('+'), mi('h'))), mo('−'), two(offset('l', 2)), mo(')')),
      binomial(offset('m', -3), offset('i', -2)),
      mo(']'),
    ),
  ];
}

function gpp4Instance(m: number, h: number, l: number): MathNode[] {
  return [
    eq(
      sub(mi('a'), mi('i')),
      two(num(-h)),
      mo('['),
      binomial(mn(String(m + 1)), mi('i')),
      mo('+'),
      row(mo('('), two(num(l)), mo('−'), mn('4'), mo(')')),
      binomial(mn(String(m - 1)), offset('i', -1)),
    ),
    row(
      mo('+'),
      row(mo('('), two(num(4 + h - m)), mo('−'), two(num(l + 2)), mo(')')),
      binomial(mn(String(m - 3)), offset('i', -2)),
      mo(']'),
    ),
  ];
}
