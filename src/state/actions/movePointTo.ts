import { indexError } from '../pointRules';
import type { Design } from '../types';

/** Moves control point `from` to position `to` in the order, shifting those between. Undo policy: one step. */
export interface MovePointToAction {
  readonly type: 'design/movePointTo';
  readonly from: number;
  readonly to: number;
}

export function movePointTo(design: Design, action: MovePointToAction): { readonly design: Design } | { readonly error: string } {
  const { points } = design;
  const error = indexError(action.from, points.length, 'point') ?? indexError(action.to, points.length, 'position');
  if (error !== null) return { error };
  const moved = points[action.from]!;
  const rest = [...points.slice(0, action.from), ...points.slice(action.from + 1)];
  return { design: { ...design, points: [...rest.slice(0, action.to), moved, ...rest.slice(action.to)] } };
}

/** Where a selected index goes when point `from` moves to `to`. */
export function indexAfterMove(index: number, from: number, to: number): number {
  if (index === from) return to;
  if (from < index && index <= to) return index - 1;
  if (to <= index && index < from) return index + 1;
  return index;
}
