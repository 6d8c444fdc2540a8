import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { DRAG_THRESHOLD, dragTransition, IDLE, type DragState, type ToolEvent } from '../../../../src/ui/editor/dragTool';
import type { Action, Point } from '../../../../src/state/types';

const down = (index: number, screen: Point, data: Point, anchor: Point, pointerId = 1): ToolEvent =>
  ({ type: 'down', pointerId, index, screen, data, anchor });
const move = (screen: Point, data: Point, pointerId = 1): ToolEvent => ({ type: 'move', pointerId, screen, data });

function run(events: readonly ToolEvent[], from: DragState = IDLE): { state: DragState; actions: Action[] } {
  let state = from;
  const actions: Action[] = [];
  for (const event of events) {
    const result = dragTransition(state, event);
    state = result.state;
    actions.push(...result.actions);
  }
  return { state, actions };
}

describe('dragTransition', () => {
  it('a press on a point selects it, marks history and enters pointing', () => {
    const { state, actions } = run([down(2, [100, 50], [1.5, 2], [1, 2])]);
    expect(state).toEqual({ phase: 'pointing', pointerId: 1, index: 2, origin: [100, 50], offset: [0.5, 0] });
    expect(actions).toEqual([{ type: 'selection/select', index: 2 }, { type: 'history/gestureBegin' }]);
  });

  it(`moves of at most ${DRAG_THRESHOLD} px keep pointing and move nothing`, () => {
    const { state, actions } = run([
      down(0, [10, 10], [0, 0], [0, 0]),
      move([13, 10], [0.3, 0]),
      move([10 + 2.1, 10 + 2.1], [0.21, 0.21]),
    ]);
    expect(state.phase).toBe('pointing');
    expect(actions.map((a) => a.type)).toEqual(['selection/select', 'history/gestureBegin']);
  });

  it('moving past the threshold enters dragging and moves the point by the pointer, keeping the grab offset', () => {
    const { state, actions } = run([
      down(1, [10, 10], [1.25, 1], [1, 1]),
      move([14, 10], [1.75, 1]),
      move([20, 5], [2.25, 3]),
    ]);
    expect(state.phase).toBe('dragging');
    expect(actions.slice(2)).toEqual([
      { type: 'design/movePoint', index: 1, point: [1.5, 1] },
      { type: 'design/movePoint', index: 1, point: [2, 3] },
    ]);
  });

  it('release commits the gesture from dragging and from pointing', () => {
    const dragged = run([down(0, [0, 0], [0, 0], [0, 0]), move([9, 0], [1, 0]), { type: 'up', pointerId: 1 }]);
    expect(dragged.state).toEqual(IDLE);
    expect(dragged.actions.at(-1)).toEqual({ type: 'history/gestureCommit' });
    const clicked = run([down(0, [0, 0], [0, 0], [0, 0]), { type: 'up', pointerId: 1 }]);
    expect(clicked.state).toEqual(IDLE);
    expect(clicked.actions.map((a) => a.type)).toEqual(['selection/select', 'history/gestureBegin', 'history/gestureCommit']);
  });

  it('Escape cancels the gesture (the point goes back) from pointing and dragging, and then ignores the release', () => {
    for (const moves of [[], [move([50, 0], [5, 0])]]) {
      const { state, actions } = run([down(0, [0, 0], [0, 0], [0, 0]), ...moves, { type: 'escape' }, { type: 'up', pointerId: 1 }]);
      expect(state).toEqual(IDLE);
      expect(actions.filter((a) => a.type.startsWith('history/gesture')).map((a) => a.type)).toEqual(['history/gestureBegin', 'history/gestureCancel']);
    }
  });

  it('a lost pointer capture commits, and a capture lost after release does nothing', () => {
    const lost = run([down(0, [0, 0], [0, 0], [0, 0]), move([9, 0], [1, 0]), { type: 'lostCapture', pointerId: 1 }]);
    expect(lost.state).toEqual(IDLE);
    expect(lost.actions.at(-1)).toEqual({ type: 'history/gestureCommit' });
    const after = run([down(0, [0, 0], [0, 0], [0, 0]), { type: 'up', pointerId: 1 }, { type: 'lostCapture', pointerId: 1 }]);
    expect(after.actions.filter((a) => a.type === 'history/gestureCommit')).toHaveLength(1);
  });

  it('in idle, moves, releases and Escape do nothing', () => {
    const { state, actions } = run([move([5, 5], [1, 1]), { type: 'up', pointerId: 1 }, { type: 'escape' }, { type: 'lostCapture', pointerId: 1 }]);
    expect(state).toEqual(IDLE);
    expect(actions).toEqual([]);
  });

  it('a second pointer neither starts a gesture nor moves or ends the first', () => {
    const { state, actions } = run([
      down(0, [0, 0], [0, 0], [0, 0], 1),
      down(3, [0, 0], [0, 0], [0, 0], 2),
      move([90, 0], [9, 0], 2),
      { type: 'up', pointerId: 2 },
      { type: 'lostCapture', pointerId: 2 },
    ]);
    expect(state).toMatchObject({ phase: 'pointing', pointerId: 1, index: 0 });
    expect(actions).toEqual([{ type: 'selection/select', index: 0 }, { type: 'history/gestureBegin' }]);
  });

  const coordinate = fc.double({ min: -1000, max: 1000, noNaN: true });
  const point = fc.tuple(coordinate, coordinate);
  const pointerId = fc.constantFrom(1, 2);
  const event: fc.Arbitrary<ToolEvent> = fc.oneof(
    fc.record({ type: fc.constant('down' as const), pointerId, index: fc.nat(9), screen: point, data: point, anchor: point }),
    fc.record({ type: fc.constant('move' as const), pointerId, screen: point, data: point }),
    fc.record({ type: fc.constant('up' as const), pointerId }),
    fc.record({ type: fc.constant('lostCapture' as const), pointerId }),
    fc.constant({ type: 'escape' as const }),
  );

  it('every gesture begun is ended exactly once, points move only inside a gesture, and idle means no open gesture', () => {
    fc.assert(
      fc.property(fc.array(event, { maxLength: 40 }), (events) => {
        let state: DragState = IDLE;
        let open = false;
        for (const e of events) {
          const result = dragTransition(state, e);
          for (const action of result.actions) {
            if (action.type === 'history/gestureBegin') {
              expect(open).toBe(false);
              open = true;
            } else if (action.type === 'history/gestureCommit' || action.type === 'history/gestureCancel') {
              expect(open).toBe(true);
              open = false;
            } else if (action.type === 'design/movePoint') {
              expect(open).toBe(true);
            }
          }
          state = result.state;
          expect(state.phase !== 'idle').toBe(open);
        }
      }),
    );
  });

  it('while dragging, the moved point is the anchor plus the pointer travel in data units', () => {
    fc.assert(
      fc.property(point, point, point, fc.array(point, { minLength: 1, maxLength: 5 }), (anchor, start, far, later) => {
        const from = down(4, [0, 0], start, anchor);
        const events = [from, move([100, 100], far), ...later.map((p) => move([200, 200], p))];
        const { actions } = run(events);
        const moved = actions.filter((a) => a.type === 'design/movePoint');
        const targets = [far, ...later];
        expect(moved).toHaveLength(targets.length);
        moved.forEach((action, i) => {
          const target = targets[i] as Point;
          if (action.type !== 'design/movePoint') throw new Error('unreachable');
          expect(action.index).toBe(4);
          expect(action.point[0]).toBeCloseTo(anchor[0] + target[0] - start[0], 9);
          expect(action.point[1]).toBeCloseTo(anchor[1] + target[1] - start[1], 9);
        });
      }),
    );
  });
});
