import { t } from '../../i18n/catalog';
import type { CurveConversion } from './conversion';
import type { ToleranceUnit } from './options';
import { inToleranceUnit } from './pageMap';
import { localDigits } from '../format/localNumber';

/** An error in the tolerance's unit, to two significant figures; below a billionth of the tolerance, 0. */
export function errorText(conversion: CurveConversion, unit: ToleranceUnit): string {
  const value = inToleranceUnit(conversion.path.maxError, unit, conversion.map);
  const floor = inToleranceUnit(conversion.tolerance, unit, conversion.map) * 1e-9;
  const shown = value < floor ? '0' : localDigits(String(Number(value.toPrecision(2))));
  return t(`exportCurve.unit.${unit}`, { value: shown });
}

/** The live line: "n Bézier segments, max error e", and whether the path is the curve itself or a fit to it. */
export function summaryText(conversion: CurveConversion, unit: ToleranceUnit): { line: string; kind: string } {
  const count = conversion.path.segments.length / 8;
  return {
    line: t('exportCurve.summary', { count, error: errorText(conversion, unit) }),
    kind: t(conversion.path.exact ? 'exportCurve.exact' : 'exportCurve.fitted'),
  };
}
