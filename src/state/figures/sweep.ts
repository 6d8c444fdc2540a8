import { gppBound, schemeError } from '../params';
import type { LineStyle, OverlaySpec } from '../teach/lessons';
import type { Scheme } from '../types';

/** The Pitolli h of Figs. 4–6; h = 1 is the B-spline, drawn thin as the papers do. */
export const PITOLLI_SWEEP: readonly number[] = [0.75, 0.5, 0.25, 1];

const STYLES: readonly LineStyle[] = ['solid', 'dashed', 'dotted'];

/** The h values a sweep uses for a scheme: Pitolli's figure values, or GPP steps above its bound; none for a B-spline. */
export function defaultSweep(scheme: Scheme): readonly number[] {
  switch (scheme.family) {
    case 'bspline':
    case 'custom':
      return [];
    case 'pitolli':
      return PITOLLI_SWEEP;
    case 'gpp': {
      const bound = gppBound(scheme.m, scheme.l);
      return [0.25, 0.5, 1, 2].map((step) => Math.round((bound + step) * 100) / 100);
    }
  }
}

/** The scheme with another h; a B-spline has none and is returned unchanged. */
function withH(scheme: Scheme, h: number): Scheme {
  return scheme.family === 'bspline' || scheme.family === 'custom' ? scheme : { ...scheme, h };
}

/** Whether h = value names the scheme's B-spline (Pitolli h = 1, GPP h = m with l absent or 2). */
function isBSpline(scheme: Scheme, h: number): boolean {
  if (scheme.family === 'pitolli') return h === 1;
  return scheme.family === 'gpp' && h === scheme.m && (scheme.l === undefined || scheme.l === 2);
}

/** The overlays of a sweep of h over the scheme's other parameters: solid, dashed, dotted in turn, the B-spline thin. */
export function sweepOverlays(scheme: Scheme, hs: readonly number[]): OverlaySpec[] {
  if (scheme.family === 'bspline' || scheme.family === 'custom') return [];
  let styled = 0;
  return hs.map((h) => {
    const label = `h = ${String(h)}`;
    if (isBSpline(scheme, h)) return { scheme: withH(scheme, h), style: 'solid', weight: 'thin', label: `${label} (B-spline)` };
    const style = STYLES[styled++ % STYLES.length]!;
    return { scheme: withH(scheme, h), style, weight: 'normal', label };
  });
}

/** The h values of a sweep that the scheme can draw (its h in range, once each), and those it cannot. */
export function drawableSweep(scheme: Scheme, hs: readonly number[]): { readonly kept: readonly number[]; readonly dropped: readonly number[] } {
  if (scheme.family === 'bspline' || scheme.family === 'custom') return { kept: [], dropped: hs };
  const kept: number[] = [];
  const dropped: number[] = [];
  for (const h of hs) (!kept.includes(h) && schemeError(withH(scheme, h)) === null ? kept : dropped).push(h);
  return { kept, dropped };
}

/** What becomes of a sweep when the scheme changes: the h values to sweep now (null: none), and what to tell the user. */
export interface SweepCarry {
  readonly sweep: readonly number[] | null;
  readonly note: string | null;
}

// 2^(m − h) and m − log2 h pick up rounding noise such as 0.30000000000000004; twelve digits give the values back.
const tidy = (x: number): number => Number(x.toPrecision(12));
const choiceKey = (s: Scheme): string => (s.family === 'gpp' && s.l !== undefined ? 'gpp-l' : s.family);
const listed = (hs: readonly number[]): string => hs.map(String).join(', ');

/** Each h of a Pitolli M = 2 sweep as the GPP (m, h) of the same mask, or the reverse; null when the two do not match. */
function twinValues(from: Scheme, to: Scheme, hs: readonly number[]): number[] | null {
  if (from.family === 'pitolli' && from.M === 2 && to.family === 'gpp' && to.l === undefined && to.m === from.N) {
    return hs.every((h) => h > 0 && h < 2) ? hs.map((h) => tidy(to.m - Math.log2(h))) : null;
  }
  if (from.family === 'gpp' && from.l === undefined && to.family === 'pitolli' && to.M === 2 && to.N === from.m) {
    return hs.map((h) => tidy(2 ** (from.m - h)));
  }
  return null;
}

/**
 * The sweep after the scheme changes from `from` to `to`: kept when every h is still valid, carried over to the
 * twin family's values when the masks are the same (Pitolli M = 2 and GPP (m, h)), else replaced by the new
 * scheme's default values or stopped (a B-spline has no h), with a note saying which.
 */
export function carrySweep(from: Scheme, to: Scheme, hs: readonly number[]): SweepCarry {
  if (to.family === 'bspline') return { sweep: null, note: 'the sweep of h stopped: a B-spline has no h' };
  const fits = (values: readonly number[]) => values.every((h) => schemeError(withH(to, h)) === null);
  if (choiceKey(from) === choiceKey(to) && fits(hs)) return { sweep: hs, note: null };
  const twins = twinValues(from, to, hs);
  if (twins !== null && fits(twins)) {
    return { sweep: twins, note: `the sweep of h carried over as h = ${listed(twins)}, the same masks as h = ${listed(hs)} before` };
  }
  const fallback = defaultSweep(to);
  return { sweep: fallback, note: `the sweep of h now runs over h = ${listed(fallback)}: h = ${listed(hs)} is outside this scheme's range` };
}
