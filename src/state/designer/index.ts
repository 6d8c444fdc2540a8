import type { Point } from '../types';

/** The first-visit hints, in the order they are shown. */
export const HINTS = ['drag', 'slider', 'figure'] as const;
export type HintId = (typeof HINTS)[number];

/** The designer's view state: not in the history, the link or the autosave. */
export interface DesignerState {
  readonly grid: boolean;
  readonly snap: boolean;
  /** Hints still to show; the app sets them at start from what the user dismissed before. */
  readonly hints: readonly HintId[];
  /** The pointer over the editor in data units, while it hovers (no button down); null otherwise. */
  readonly hover: Point | null;
}

export type DesignerAction =
  | { readonly type: 'designer/setGrid'; readonly on: boolean }
  | { readonly type: 'designer/setSnap'; readonly on: boolean }
  | { readonly type: 'designer/showHints'; readonly hints: readonly HintId[] }
  | { readonly type: 'designer/dismissHint'; readonly hint: HintId }
  | { readonly type: 'designer/hover'; readonly point: Point | null };

export const initialDesigner: DesignerState = { grid: false, snap: false, hints: [], hover: null };

export function isDesignerAction(action: { readonly type: string }): action is DesignerAction {
  return action.type.startsWith('designer/');
}

/** The designer state after one of its actions; an unknown or no-op action returns it unchanged. */
export function reduceDesigner(state: DesignerState, action: DesignerAction): DesignerState {
  switch (action.type) {
    case 'designer/setGrid':
      return action.on === state.grid ? state : { ...state, grid: action.on };
    case 'designer/setSnap':
      // Snapping goes to the grid, so the grid is shown with it.
      if (action.on === state.snap) return state;
      return action.on ? { ...state, snap: true, grid: true } : { ...state, snap: false };
    case 'designer/showHints': {
      const hints = HINTS.filter((hint) => action.hints.includes(hint));
      return hints.length === state.hints.length && hints.every((h, i) => h === state.hints[i]) ? state : { ...state, hints };
    }
    case 'designer/dismissHint':
      return state.hints.includes(action.hint) ? { ...state, hints: state.hints.filter((hint) => hint !== action.hint) } : state;
    case 'designer/hover': {
      const { point } = action;
      if (point === null) return state.hover === null ? state : { ...state, hover: null };
      if (!Number.isFinite(point[0]) || !Number.isFinite(point[1])) return state;
      return state.hover !== null && state.hover[0] === point[0] && state.hover[1] === point[1] ? state : { ...state, hover: point };
    }
    default:
      return state;
  }
}
