import { gppBound } from '../params';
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
