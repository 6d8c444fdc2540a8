import type { ImportedPath } from '../points/importedPath';
import type { Point } from '../types';
import type { FitReport } from '../actions/fitPolygon';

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
  /** An SVG path read to fit a control polygon to (curves, or several subpaths), until another is read or it is forgotten. */
  readonly imported: ImportedPath | null;
  /** The last fit of a control polygon to it. */
  readonly fit: FitReport | null;
}

export type DesignerAction =
  | { readonly type: 'designer/setGrid'; readonly on: boolean }
  | { readonly type: 'designer/setSnap'; readonly on: boolean }
  | { readonly type: 'designer/showHints'; readonly hints: readonly HintId[] }
  | { readonly type: 'designer/dismissHint'; readonly hint: HintId }
  | { readonly type: 'designer/hover'; readonly point: Point | null }
  | { readonly type: 'designer/importPath'; readonly path: ImportedPath }
  | { readonly type: 'designer/chooseSubpath'; readonly index: number }
  | { readonly type: 'designer/forgetPath' };

export const initialDesigner: DesignerState = { grid: false, snap: false, hints: [], hover: null, imported: null, fit: null };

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
    case 'designer/importPath':
      return action.path.subpaths.length === 0 ? state : { ...state, imported: { ...action.path, chosen: 0 }, fit: null };
    case 'designer/chooseSubpath': {
      const { imported } = state;
      if (imported === null || !Number.isInteger(action.index) || action.index < 0 || action.index >= imported.subpaths.length) return state;
      return action.index === imported.chosen ? state : { ...state, imported: { ...imported, chosen: action.index } };
    }
    case 'designer/forgetPath':
      return state.imported === null && state.fit === null ? state : { ...state, imported: null, fit: null };
    default:
      return state;
  }
}
