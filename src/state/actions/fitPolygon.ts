import { MAX_FIT_POINTS } from '../../core/budgets';
import { t } from '../../i18n/catalog';
import type { FitPolygonInput } from '../../worker/fit/fitJobs';
import { compareCountError } from '../compare/outcome';
import type { Design, Point } from '../types';
import type { ImportedPath } from '../points/importedPath';
import { setPoints } from './setPoints';

/** A finished fit, or why it failed: the fit itself runs off the page (worker/fit), never in the reducer. */
export type FitOutcome =
  | { readonly ok: true; readonly points: readonly Point[]; readonly iterations: number; readonly maxError: number }
  | { readonly ok: false; readonly error: string };

/**
 * The result of fitting n control points to the imported path's chosen subpath under the design's scheme as it
 * is set (closed or open as the subpath, the design's ends): least squares with parameter correction (core's
 * fitControlPolygon, in the fit worker). Undo policy: one step, like any design change outside a gesture.
 */
export interface FitPolygonAction {
  readonly type: 'points/fitPolygon';
  readonly n: number;
  /** Index of the subpath fitted. */
  readonly subpath: number;
  readonly outcome: FitOutcome;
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

export { MAX_FIT_POINTS };

const failure = (error: string) => ({ error: t('curvesIn.fitFailed', { error }) });

/** What the fit worker is asked for a fit of n points to the chosen subpath, or why there is nothing to fit (the outcome's error). */
export function fitRequest(design: Design, imported: ImportedPath | null, n: number): { readonly subpath: number; readonly input: FitPolygonInput } | { readonly error: string } {
  const sub = imported?.subpaths[imported.chosen];
  if (imported === null || sub === undefined) return { error: t('curvesIn.noPath') };
  if (!Number.isInteger(n) || n < 2 || n > MAX_FIT_POINTS) return { error: t('curvesIn.countRange', { max: String(MAX_FIT_POINTS), value: String(n) }) };
  return { subpath: imported.chosen, input: { samples: sub.samples, n, scheme: design.scheme, closed: sub.closed, ends: design.ends } };
}

export function fitPolygon(design: Design, imported: ImportedPath | null, action: FitPolygonAction): { readonly design: Design; readonly report: FitReport } | { readonly error: string } {
  const sub = imported?.subpaths[action.subpath];
  // A fit that finishes after its path was forgotten or replaced is of nothing shown.
  if (imported === null || sub === undefined || imported.chosen !== action.subpath) return failure(t('curvesIn.noPath'));
  const { outcome, n } = action;
  if (!outcome.ok) return failure(outcome.error);
  const set = setPoints(design, { type: 'design/setPoints', points: outcome.points, closed: sub.closed });
  if ('error' in set) return failure(set.error);
  const compare = compareCountError(set.design, n, sub.closed);
  if (compare !== null) return failure(compare);
  return { design: set.design, report: { n, subpath: action.subpath, maxError: outcome.maxError, iterations: outcome.iterations, points: set.design.points } };
}
