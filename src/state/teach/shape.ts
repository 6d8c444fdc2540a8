import type { Point } from '../types';

/** A straight line through two points in data coordinates, so it stays put when the view pans or zooms. */
export interface LineEnds {
  readonly from: Point;
  readonly to: Point;
}

export type LineEnd = 'from' | 'to';

/** Shape checks: the line tool, the convexity badge and the curvature comb. */
export interface ShapeState {
  readonly comb: boolean;
  /** The comb's length as a power of two times its automatic length: −3 … 3 (⅛× … 8×), 0 by default. */
  readonly combScale: number;
  readonly lineTool: boolean;
  readonly line: LineEnds | null;
  /** While an end is being drawn or dragged: which one, and the line to restore on Escape. */
  readonly editing: { readonly end: LineEnd; readonly before: LineEnds | null } | null;
}

export type ShapeAction =
  | { readonly type: 'shape/setComb'; readonly on: boolean }
  | { readonly type: 'shape/setCombScale'; readonly scale: number }
  | { readonly type: 'shape/setLineTool'; readonly on: boolean }
  /** A press on the background: a new line starts there, its `to` end follows the pointer. */
  | { readonly type: 'shape/lineStart'; readonly at: Point }
  /** A press on an end of the line: that end follows the pointer. */
  | { readonly type: 'shape/lineGrab'; readonly end: LineEnd }
  | { readonly type: 'shape/lineMove'; readonly to: Point }
  | { readonly type: 'shape/lineCommit' }
  | { readonly type: 'shape/lineCancel' }
  | { readonly type: 'shape/clearLine' };

export const initialShape: ShapeState = { comb: false, combScale: 0, lineTool: false, line: null, editing: null };

/** The comb scale's range, in powers of two of the automatic length. */
export const COMB_SCALE_RANGE = 3;

const finite = (p: Point): boolean => Number.isFinite(p[0]) && Number.isFinite(p[1]);
const samePoint = (a: Point, b: Point): boolean => a[0] === b[0] && a[1] === b[1];

/** The state with the edit undone: the line as it was before the press. */
function cancelled(state: ShapeState): ShapeState {
  return state.editing === null ? state : { ...state, line: state.editing.before, editing: null };
}

/** The shape-checks slice after one action. Points that are not finite, and edits without a press, change nothing. */
export function reduceShape(state: ShapeState, action: ShapeAction): ShapeState {
  switch (action.type) {
    case 'shape/setComb':
      return action.on === state.comb ? state : { ...state, comb: action.on };
    case 'shape/setCombScale': {
      if (!Number.isFinite(action.scale)) return state;
      const scale = Math.min(COMB_SCALE_RANGE, Math.max(-COMB_SCALE_RANGE, Math.round(action.scale * 4) / 4));
      return scale === state.combScale ? state : { ...state, combScale: scale };
    }
    case 'shape/setLineTool':
      if (action.on === state.lineTool) return state;
      return { ...(action.on ? state : cancelled(state)), lineTool: action.on };
    case 'shape/lineStart':
      if (!state.lineTool || !finite(action.at)) return state;
      return { ...cancelled(state), line: { from: action.at, to: action.at }, editing: { end: 'to', before: cancelled(state).line } };
    case 'shape/lineGrab':
      if (!state.lineTool || state.line === null || state.editing !== null) return state;
      return { ...state, editing: { end: action.end, before: state.line } };
    case 'shape/lineMove':
      if (state.editing === null || state.line === null || !finite(action.to)) return state;
      return { ...state, line: { ...state.line, [state.editing.end]: action.to } };
    case 'shape/lineCommit':
      if (state.editing === null) return state;
      // A click without a drag draws no line: keep the one there was.
      if (state.line === null || samePoint(state.line.from, state.line.to)) return cancelled(state);
      return { ...state, editing: null };
    case 'shape/lineCancel':
      return cancelled(state);
    case 'shape/clearLine':
      return state.line === null && state.editing === null ? state : { ...state, line: null, editing: null };
  }
}
