import type { MaskInfo } from '../../core/index';
import type { Scheme } from '../../state/types';
import { supportInterval } from './limitKind';
import { formatNumber, superscript } from '../../text/number';
import { curveVerdict, operatorVerdict, type Verdict } from './verdict';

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

/** The two shape verdicts the panel shows: for S f (with Function mode's finding) and for the curve (this polygon). */
export interface ShapeVerdicts {
  readonly operator: Verdict;
  readonly curve: Verdict;
}

/**
 * The properties panel's lines for a mask with dilation M, from what maskInfo reports; the verdicts default to
 * what the theorems alone say (no computed check).
 */
export function maskInfoRows(info: MaskInfo, dilation: number, _scheme?: Scheme, verdicts?: ShapeVerdicts): PropertyRow[] {
  const r = info.factors;
  const degree = info.reproductionDegree;
  const [first, last] = supportInterval(info);
  const shape = verdicts ?? { operator: operatorVerdict(info, null), curve: curveVerdict(info, null) };
  return [
    { key: 'support', label: 'Support of φ', value: `[${formatNumber(first)}, ${formatNumber(last)}]` },
    { key: 'smoothness', label: 'Smoothness', value: `${smoothnessText(info.smoothness)}: ${info.test}` },
    { key: 'factors', label: 'Factors', value: `${factorText(dilation)}${r === 1 ? '' : superscript(r)} divides the symbol (r = ${r})` },
    {
      key: 'reproduction',
      label: 'S f reproduces',
      value: degree >= 1 ? `polynomials of degree ≤ ${degree} (linear functions)` : 'constants only (degree 0)',
    },
    { key: 'shape', label: 'Shape preserving', value: `S f: ${shape.operator.text}` },
    { key: 'curve-shape', label: 'Convex curve', value: shape.curve.text },
    {
      key: 'tp',
      label: 'Total positivity',
      value: `${info.totalPositivity.proven ? 'proven' : 'not proven'}: ${info.totalPositivity.reason}`,
    },
  ];
}
