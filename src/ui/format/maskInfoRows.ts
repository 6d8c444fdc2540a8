import type { MaskInfo } from '../../core/index';
import type { Scheme } from '../../state/types';
import { supportInterval } from './limitKind';
import { superscript } from '../../text/number';
import { curveVerdict, operatorVerdict, type Verdict } from './verdict';
import { t } from '../../i18n/catalog';
import { regularityText, tpReasonText } from './reasons';
import { intervalText, localNumber } from './localNumber';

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
  return r < 0 ? t('properties.notContinuous') : `C${superscript(r)}`;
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
    { key: 'support', label: t('properties.support'), value: intervalText(localNumber(first), localNumber(last)) },
    { key: 'smoothness', label: t('properties.smoothness'), value: `${smoothnessText(info.smoothness)}: ${regularityText(info)}` },
    { key: 'factors', label: t('properties.factors'), value: t('properties.divides', { factor: `${factorText(dilation)}${r === 1 ? '' : superscript(r)}`, r: String(r) }) },
    {
      key: 'reproduction',
      label: t('properties.reproduces'),
      value: degree >= 1 ? t('properties.linear', { degree: String(degree) }) : t('properties.constants'),
    },
    { key: 'shape', label: t('properties.shape'), value: `S f: ${shape.operator.text}` },
    { key: 'curve-shape', label: t('properties.convexCurve'), value: shape.curve.text },
    {
      key: 'tp',
      label: t('properties.tp'),
      value: `${t(info.totalPositivity.proven ? 'verdict.word.proven' : 'verdict.word.not-proven')}: ${tpReasonText(info.totalPositivity)}`,
    },
  ];
}
