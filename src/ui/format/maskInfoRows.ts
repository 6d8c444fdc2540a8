import type { MaskInfo } from '../../core/index';
import type { Scheme } from '../../state/types';
import { formatNumber, superscript } from './number';

/** One line of the properties panel. */
export interface PropertyRow {
  readonly key: string;
  readonly label: string;
  readonly value: string;
}

/** The factor 1 + z + … + z^(M−1) written out for M = 2, 3 and abbreviated above. */
export function factorText(dilation: number): string {
  if (dilation === 2) return '(1 + z)';
  if (dilation === 3) return '(1 + z + z²)';
  return `(1 + z + … + z${superscript(dilation - 1)})`;
}

/** Smoothness C^r of φ as "C²"; r = −1 means φ is not even continuous. */
export function smoothnessText(r: number): string {
  return r < 0 ? 'not continuous' : `C${superscript(r)}`;
}

/** The properties panel's lines for a mask with dilation M, from what maskInfo reports; the scheme adds its own condition. */
export function maskInfoRows(info: MaskInfo, dilation: number, scheme?: Scheme): PropertyRow[] {
  const r = info.factors;
  const degree = info.reproductionDegree;
  return [
    { key: 'support', label: 'Support of φ', value: `[${info.support.map((v) => formatNumber(v)).join(', ')}]` },
    { key: 'smoothness', label: 'Smoothness', value: `${smoothnessText(info.smoothness)}: ${info.test}` },
    { key: 'factors', label: 'Factors', value: `${factorText(dilation)}${r === 1 ? '' : superscript(r)} divides the symbol (r = ${r})` },
    {
      key: 'reproduction',
      label: 'S f reproduces',
      value: degree >= 1 ? `polynomials of degree ≤ ${degree} (linear functions)` : 'constants only (degree 0)',
    },
    { key: 'shape', label: 'Shape preserving', value: shapeText(info, dilation, scheme) },
    {
      key: 'tp',
      label: 'Total positivity',
      value: `${info.totalPositivity.proven ? 'proven' : 'not proven'}: ${info.totalPositivity.reason}`,
    },
  ];
}

/**
 * Whether S f keeps monotonicity and convexity, and why: it does exactly when it reproduces linear functions,
 * which needs r ≥ 2 box factors and a symmetric mask. For Pitolli (h ≠ 1) r ≥ 2 is N ≥ 5 − M (docs/math.md).
 */
export function shapeText(info: MaskInfo, dilation: number, scheme?: Scheme): string {
  const r = info.factors;
  const factors = `r = ${r} ${r >= 2 ? '≥' : '<'} 2 factors ${factorText(dilation)}`;
  const condition = scheme?.family === 'pitolli' ? ` (${pitolliCondition(scheme.h, scheme.N, scheme.M)})` : '';
  if (info.shapePreserving) {
    return `yes: ${factors}${condition}, so S f reproduces linear functions and keeps monotonicity and convexity`;
  }
  if (r < 2) {
    const needs = condition || ' (needs r ≥ 2; for Pitolli N ≥ 5 − M)';
    return `no: only ${factors}${needs}, so S f reproduces only constants and may lose monotonicity and convexity`;
  }
  if (!info.symmetric) return 'no: the mask is not symmetric, so S f with ξ_k = k + L/2 does not reproduce linear functions';
  return `not proven: S f reproduces linear functions (${factors}), but no theorem makes φ totally positive here, which shape preservation needs`;
}

/** Pitolli's shape condition with the numbers put in; h = 1 is the B-spline, which has N + 1 factors whatever N is. */
function pitolliCondition(h: number, N: number, M: number): string {
  if (h === 1) return 'h = 1: the B-spline';
  return `N = ${N} ${N >= 5 - M ? '≥' : '<'} 5 − M = ${5 - M}`;
}
