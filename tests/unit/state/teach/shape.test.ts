import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { initialState } from '../../../../src/state/defaults';
import { reduce } from '../../../../src/state/reducer';
import { initialShape, reduceShape, type ShapeAction, type ShapeState } from '../../../../src/state/teach/shape';

const run = (actions: readonly ShapeAction[], from: ShapeState = initialShape): ShapeState => actions.reduce(reduceShape, from);
const toolOn = run([{ type: 'shape/setLineTool', on: true }]);
const drawn = run([
  { type: 'shape/lineStart', at: [0, 0] },
  { type: 'shape/lineMove', to: [1, 2] },
  { type: 'shape/lineCommit' },
], toolOn);

describe('reduceShape(state, action)', () => {
  it('starts with no line, the tool off and the comb hidden', () => {
    expect(initialShape).toEqual({ comb: false, combScale: 0, lineTool: false, line: null, editing: null });
  });

  it('toggles the comb, and returns the same state when nothing changes', () => {
    const on = reduceShape(initialShape, { type: 'shape/setComb', on: true });
    expect(on.comb).toBe(true);
    expect(reduceShape(on, { type: 'shape/setComb', on: true })).toBe(on);
  });

  it('draws a line by a press, moves and a release, in data coordinates', () => {
    expect(drawn.line).toEqual({ from: [0, 0], to: [1, 2] });
    expect(drawn.editing).toBeNull();
  });

  it('ignores drawing while the line tool is off', () => {
    expect(reduceShape(initialShape, { type: 'shape/lineStart', at: [0, 0] })).toBe(initialShape);
  });

  it('Escape while drawing restores the line there was before the press', () => {
    const redrawing = run([{ type: 'shape/lineStart', at: [5, 5] }, { type: 'shape/lineMove', to: [6, 7] }], drawn);
    expect(redrawing.line).toEqual({ from: [5, 5], to: [6, 7] });
    expect(reduceShape(redrawing, { type: 'shape/lineCancel' }).line).toEqual({ from: [0, 0], to: [1, 2] });
  });

  it('a click without a drag keeps the previous line', () => {
    const clicked = run([{ type: 'shape/lineStart', at: [9, 9] }, { type: 'shape/lineCommit' }], drawn);
    expect(clicked.line).toEqual(drawn.line);
    expect(clicked.editing).toBeNull();
  });

  it('drags either end of an existing line, and Escape puts it back', () => {
    const moved = run([{ type: 'shape/lineGrab', end: 'from' }, { type: 'shape/lineMove', to: [-3, 4] }], drawn);
    expect(moved.line).toEqual({ from: [-3, 4], to: [1, 2] });
    expect(reduceShape(moved, { type: 'shape/lineCommit' }).line).toEqual({ from: [-3, 4], to: [1, 2] });
    expect(reduceShape(moved, { type: 'shape/lineCancel' }).line).toEqual({ from: [0, 0], to: [1, 2] });
  });

  it('turning the tool off cancels an edit but keeps the committed line for next time', () => {
    const editing = run([{ type: 'shape/lineGrab', end: 'to' }, { type: 'shape/lineMove', to: [8, 8] }], drawn);
    const off = reduceShape(editing, { type: 'shape/setLineTool', on: false });
    expect(off).toMatchObject({ lineTool: false, line: { from: [0, 0], to: [1, 2] }, editing: null });
  });

  it('ignores points that are not finite', () => {
    expect(reduceShape(toolOn, { type: 'shape/lineStart', at: [Number.NaN, 0] })).toBe(toolOn);
    const started = reduceShape(toolOn, { type: 'shape/lineStart', at: [0, 0] });
    expect(reduceShape(started, { type: 'shape/lineMove', to: [Number.POSITIVE_INFINITY, 0] })).toBe(started);
  });

  it('clears the line', () => {
    expect(reduceShape(drawn, { type: 'shape/clearLine' }).line).toBeNull();
  });

  it('never leaves a committed line with two equal ends, whatever the actions', () => {
    const point = fc.tuple(fc.integer({ min: -3, max: 3 }), fc.integer({ min: -3, max: 3 }));
    const action: fc.Arbitrary<ShapeAction> = fc.oneof(
      fc.boolean().map((on) => ({ type: 'shape/setLineTool', on }) as const),
      point.map((at) => ({ type: 'shape/lineStart', at }) as const),
      fc.constantFrom('from', 'to').map((end) => ({ type: 'shape/lineGrab', end }) as const),
      point.map((to) => ({ type: 'shape/lineMove', to }) as const),
      fc.constant({ type: 'shape/lineCommit' } as const),
      fc.constant({ type: 'shape/lineCancel' } as const),
    );
    fc.assert(
      fc.property(fc.array(action, { maxLength: 30 }), (actions) => {
        const state = run(actions);
        if (state.editing !== null || state.line === null) return true;
        return state.line.from[0] !== state.line.to[0] || state.line.from[1] !== state.line.to[1];
      }),
    );
  });
});

describe('the shape slice in the app state', () => {
  it('is view state: drawing a line leaves the design and the history alone', () => {
    const start = initialState();
    const next = [
      { type: 'shape/setLineTool', on: true },
      { type: 'shape/lineStart', at: [0, 0] },
      { type: 'shape/lineMove', to: [1, 1] },
      { type: 'shape/lineCommit' },
    ].reduce((s, a) => reduce(s, a as ShapeAction), start);
    expect(next.teach.shape.line).toEqual({ from: [0, 0], to: [1, 1] });
    expect(next.design).toBe(start.design);
    expect(next.history).toBe(start.history);
  });
});
