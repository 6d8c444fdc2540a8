import { choiceOf, familyOf, PITOLLI_SWEEP } from '../../schemes/index';
import { schemeError } from '../params';
import type { LineStyle, OverlaySpec } from '../teach/lessons';
import type { Scheme } from '../types';
import { decimalMark, t } from '../../i18n/catalog';

export { PITOLLI_SWEEP };

const STYLES: readonly LineStyle[] = ['solid', 'dashed', 'dotted'];

/** The parameter a sweep of the scheme varies (Pitolli's and GPP's h), or null for a family with none (a B-spline). */
export function sweepParam(scheme: Scheme): string | null {
  return familyOf(scheme).sweep?.param ?? null;
}

/** The values a sweep uses for a scheme: its family's (Pitolli's figure values, GPP steps above its bound); none without. */
export function defaultSweep(scheme: Scheme): readonly number[] {
  return familyOf(scheme).sweep?.defaults(scheme) ?? [];
}

/** The scheme with the swept parameter at `value`; a family without one returns it unchanged. */
export function withSwept(scheme: Scheme, value: number): Scheme {
  const param = sweepParam(scheme);
  return param === null ? scheme : ({ ...scheme, [param]: value } as Scheme);
}

/** The overlays of a sweep over the scheme's other parameters: solid, dashed, dotted in turn, the B-spline thin. */
export function sweepOverlays(scheme: Scheme, values: readonly number[]): OverlaySpec[] {
  const rule = familyOf(scheme).sweep;
  if (rule === null) return [];
  let styled = 0;
  return values.map((value) => {
    const label = `${rule.param} = ${String(value)}`;
    if (rule.isBSpline(scheme, value)) return { scheme: withSwept(scheme, value), style: 'solid', weight: 'thin', label: `${label} (B-spline)` };
    const style = STYLES[styled++ % STYLES.length]!;
    return { scheme: withSwept(scheme, value), style, weight: 'normal', label };
  });
}

/** The values of a sweep that the scheme can draw (in range, once each), and those it cannot. */
export function drawableSweep(scheme: Scheme, values: readonly number[]): { readonly kept: readonly number[]; readonly dropped: readonly number[] } {
  if (sweepParam(scheme) === null) return { kept: [], dropped: values };
  const kept: number[] = [];
  const dropped: number[] = [];
  for (const value of values) (!kept.includes(value) && schemeError(withSwept(scheme, value)) === null ? kept : dropped).push(value);
  return { kept, dropped };
}

/** What becomes of a sweep when the scheme changes: the values to sweep now (null: none), and what to tell the user. */
export interface SweepCarry {
  readonly sweep: readonly number[] | null;
  readonly note: string | null;
}

/** "0.75, 0.5", or "0,75; 0,5" where the decimal mark is a comma. */
function listed(values: readonly number[]): string {
  const mark = decimalMark();
  return mark === '.' ? values.map(String).join(', ') : values.map((value) => String(value).replace('.', mark).replace(/^-/, '−')).join('; ');
}

/** Each value of the sweep as the same mask under `to`'s family (Pitolli M = 2 and GPP (m, h)); null when they do not match. */
function twinValues(from: Scheme, to: Scheme, values: readonly number[]): number[] | null {
  const param = sweepParam(to);
  if (param === null) return null;
  const twins: number[] = [];
  for (const value of values) {
    const swept = withSwept(from, value);
    const twin = familyOf(swept).twins(swept).find((candidate) => {
      const scheme = candidate.scheme as Scheme;
      return choiceOf(scheme) === choiceOf(to)
        && Object.entries(scheme).every(([key, v]) => key === param || (to as unknown as Record<string, unknown>)[key] === v);
    });
    if (twin === undefined) return null;
    twins.push((twin.scheme as unknown as Record<string, number>)[param]!);
  }
  return twins;
}

/**
 * The sweep after the scheme changes from `from` to `to`: kept when every value is still valid, carried over to
 * the twin family's values when the masks are the same (Pitolli M = 2 and GPP (m, h)), else replaced by the new
 * scheme's default values or stopped (a B-spline has nothing to sweep), with a note saying which.
 */
export function carrySweep(from: Scheme, to: Scheme, values: readonly number[]): SweepCarry {
  const param = sweepParam(to);
  if (param === null) {
    const swept = sweepParam(from) ?? 'h';
    return { sweep: null, note: t('change.sweepNone', { param: swept, scheme: familyOf(to).label(to) }) };
  }
  const fits = (candidates: readonly number[]) => candidates.every((value) => schemeError(withSwept(to, value)) === null);
  if (choiceOf(from) === choiceOf(to) && fits(values)) return { sweep: values, note: null };
  const twins = twinValues(from, to, values);
  if (twins !== null && fits(twins)) {
    return { sweep: twins, note: t('change.sweepTwins', { param, values: listed(twins), from: sweepParam(from) ?? param, before: listed(values) }) };
  }
  const fallback = defaultSweep(to);
  return { sweep: fallback, note: t('change.sweepDefault', { param, values: listed(fallback), from: sweepParam(from) ?? param, before: listed(values) }) };
}
