import { pointCountError } from '../design';
import { pointError, roundPoint } from '../pointRules';
import type { Design, Point } from '../types';
import { t } from '../../i18n/catalog';

/**
 * Replaces every control point at once (a pasted table, an imported SVG path), and optionally whether the
 * polygon is closed. Undo policy: one step, like any design change outside a gesture.
 */
export interface SetPointsAction {
  readonly type: 'design/setPoints';
  readonly points: readonly Point[];
  readonly closed?: boolean;
}

/** Why the design cannot take these points, or null: the same rules as for points moved or inserted one by one. */
export function setPointsError(design: Design, points: readonly Point[], closed = design.closed): string | null {
  // The count first: it is cheap, and the rule for too many points is in it.
  const countError = pointCountError(design.scheme, points.length, closed);
  if (countError !== null) return countError;
  for (const [i, point] of points.entries()) {
    const error = pointError(point);
    if (error !== null) return `point ${i + 1}: ${error}`;
  }
  return null;
}

export function setPoints(design: Design, action: SetPointsAction): { readonly design: Design } | { readonly error: string } {
  const closed = action.closed ?? design.closed;
  const error = setPointsError(design, action.points, closed);
  if (error !== null) return { error: t('refuse.edit.notSet', { error }) };
  return { design: { ...design, points: action.points.map(roundPoint), closed } };
}
