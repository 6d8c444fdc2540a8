import { fitControlPolygon, limitCurveDistance } from '../../core/index';
import { makeMask } from '../../schemes/index';
import { t } from '../../i18n/catalog';
import { compareCountError } from '../compare/outcome';
import type { Design, Point } from '../types';
import type { ImportedPath } from '../points/importedPath';
import { setPoints } from './setPoints';

/**
 * Fits n control points to the imported path's chosen subpath under the design's scheme as it is set (closed
 * or open as the subpath, the design's ends): least squares with parameter correction (core's fitControlPolygon).
 * Undo policy: one step, like any design change outside a gesture.
 */
export interface FitPolygonAction {
  readonly type: 'points/fitPolygon';
  readonly n: number;
}

/** What the last fit did: its size, the subpath, and its error measured on the points as the design holds them. */
export interface FitReport {
  readonly n: number;
  /** Index of the subpath fitted. */
  readonly subpath: number;
  /** The two-sided distance between the subpath and the fitted design's limit curve, in the drawing's units. */
  readonly maxError: number;
  readonly iterations: number;
  /** The design's points just after the fit: while they are the design's, the fit is what is shown. */
  readonly points: readonly Point[];
}

/** Most points a fit takes: its linear system has 2n unknowns, and a polygon for a fitted shape rarely needs more. */
export const MAX_FIT_POINTS = 200;

export function fitPolygon(design: Design, imported: ImportedPath | null, action: FitPolygonAction): { readonly design: Design; readonly report: FitReport } | { readonly error: string } {
  const fail = (error: string) => ({ error: t('curvesIn.fitFailed', { error }) });
  if (imported === null) return fail(t('curvesIn.noPath'));
  const sub = imported.subpaths[imported.chosen];
  if (sub === undefined) return fail(t('curvesIn.noPath'));
  const { n } = action;
  if (!Number.isInteger(n) || n < 2 || n > MAX_FIT_POINTS) return fail(t('curvesIn.countRange', { max: String(MAX_FIT_POINTS), value: String(n) }));
  const { closed } = sub;
  try {
    const mask = makeMask(design.scheme);
    const fit = fitControlPolygon(sub.samples, n, mask, { closed, ends: design.ends });
    const points: Point[] = [];
    for (let j = 0; j < n; j++) points.push([fit.points[2 * j]!, fit.points[2 * j + 1]!]);
    const set = setPoints(design, { type: 'design/setPoints', points, closed });
    if ('error' in set) return fail(set.error);
    const compare = compareCountError(set.design, n, closed);
    if (compare !== null) return fail(compare);
    // The error of the points as kept (on the 1e-4 grid), not as solved.
    const kept = Float64Array.from(set.design.points.flat());
    const maxError = limitCurveDistance(sub.samples, kept, mask, { closed, ends: design.ends });
    return { design: set.design, report: { n, subpath: imported.chosen, maxError, iterations: fit.iterations, points: set.design.points } };
  } catch (error) {
    return fail(error instanceof Error ? error.message.replace(/\.$/, '') : String(error));
  }
}
