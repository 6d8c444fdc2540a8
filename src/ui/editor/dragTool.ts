import type { Action, Point } from '../../state/types';

/** Screen pixels a pointer must travel before a press on a point becomes a drag. */
export const DRAG_THRESHOLD = 3;

/**
 * The drag tool, as states: idle → pointing (pressed on a point) → dragging (moved past the
 * threshold). `offset` is pointer minus point in data units, so the point does not jump to the cursor.
 */
export type DragState =
  | { readonly phase: 'idle' }
  | { readonly phase: 'pointing'; readonly pointerId: number; readonly index: number; readonly origin: Point; readonly offset: Point }
  | { readonly phase: 'dragging'; readonly pointerId: number; readonly index: number; readonly offset: Point };

/** What the view reports to the tool; `screen` is in pixels, `data` the same position in data units. */
export type ToolEvent =
  | { readonly type: 'down'; readonly pointerId: number; readonly index: number; readonly screen: Point; readonly data: Point; readonly anchor: Point }
  | { readonly type: 'move'; readonly pointerId: number; readonly screen: Point; readonly data: Point }
  | { readonly type: 'up'; readonly pointerId: number }
  | { readonly type: 'lostCapture'; readonly pointerId: number }
  | { readonly type: 'escape' };

export interface Transition {
  readonly state: DragState;
  /** Actions to dispatch, in order; empty when the event did not concern the tool. */
  readonly actions: readonly Action[];
}

export const IDLE: DragState = { phase: 'idle' };

const unchanged = (state: DragState): Transition => ({ state, actions: [] });

/** The next tool state and the actions one event causes. */
export function dragTransition(state: DragState, event: ToolEvent): Transition {
  if (event.type === 'down') {
    if (state.phase !== 'idle') return unchanged(state);
    const offset: Point = [event.data[0] - event.anchor[0], event.data[1] - event.anchor[1]];
    return {
      state: { phase: 'pointing', pointerId: event.pointerId, index: event.index, origin: event.screen, offset },
      actions: [{ type: 'selection/select', index: event.index }, { type: 'history/gestureBegin' }],
    };
  }
  if (state.phase === 'idle') return unchanged(state);
  switch (event.type) {
    case 'move': {
      if (event.pointerId !== state.pointerId) return unchanged(state);
      if (state.phase === 'pointing') {
        const travelled = Math.hypot(event.screen[0] - state.origin[0], event.screen[1] - state.origin[1]);
        if (travelled <= DRAG_THRESHOLD) return unchanged(state);
      }
      const { pointerId, index, offset } = state;
      const point: Point = [event.data[0] - offset[0], event.data[1] - offset[1]];
      return { state: { phase: 'dragging', pointerId, index, offset }, actions: [{ type: 'design/movePoint', index, point }] };
    }
    case 'up':
    case 'lostCapture':
      if (event.pointerId !== state.pointerId) return unchanged(state);
      return { state: IDLE, actions: [{ type: 'history/gestureCommit' }] };
    case 'escape':
      return { state: IDLE, actions: [{ type: 'history/gestureCancel' }] };
  }
}
