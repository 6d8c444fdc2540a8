import { describe, expect, it } from 'vitest';
import { initialState } from '../../../src/state/defaults';
import { reduce } from '../../../src/state/reducer';
import type { Action } from '../../../src/state/types';
import { UNDO_POLICY } from '../../../src/state/undoPolicy';

const state = initialState();

describe('the undo policy table', () => {
  it("declares gestures, undo and redo as 'gesture'", () => {
    for (const type of ['history/gestureBegin', 'history/gestureCommit', 'history/gestureCancel', 'history/undo', 'history/redo'] as const) expect(UNDO_POLICY[type]).toBe('gesture');
  });

  it("records one undo step for a 'step' action, and none for a 'none' one", () => {
    const steps: Action[] = [
      { type: 'design/setClosed', closed: false },
      { type: 'design/setLevel', level: 3 },
      { type: 'design/movePoint', index: 0, point: [0.125, 0.25] },
    ];
    for (const action of steps) {
      expect(UNDO_POLICY[action.type]).toBe('step');
      expect(reduce(state, action).history.past).toHaveLength(state.history.past.length + 1);
    }
    const others: Action[] = [{ type: 'view/setShowLevels', show: true }, { type: 'selection/select', index: 1 }];
    for (const action of others) {
      expect(UNDO_POLICY[action.type]).toBe('none');
      const next = reduce(state, action);
      expect(next).not.toBe(state);
      expect(next.history).toBe(state.history);
    }
  });
});
