import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { indexAfterMove } from '../../../../src/state/actions/movePointTo';
import { initialState } from '../../../../src/state/defaults';
import { reduce } from '../../../../src/state/reducer';
import type { Action, AppState, Point } from '../../../../src/state/types';
import { deepFreeze } from '../arbitraries';

const run = (state: AppState, actions: readonly Action[]): AppState => actions.reduce(reduce, state);
const lastNotice = (state: AppState) => state.notices[state.notices.length - 1]?.text ?? '';
const square: readonly Point[] = [[0, 0], [1, 0], [1, 1], [0, 1]];

describe('design/setPoints', () => {
  it('replaces every point (rounded to 1e-4) as one undo step', () => {
    const start = deepFreeze(initialState());
    const next = reduce(start, { type: 'design/setPoints', points: [[0.123456, 0], ...square.slice(1)] });
    expect(next.design.points).toEqual([[0.1235, 0], [1, 0], [1, 1], [0, 1]]);
    expect(next.history.past).toEqual([start.design]);
    expect(reduce(next, { type: 'history/undo' }).design).toBe(start.design);
  });

  it('sets closed when asked, and checks the point count against it', () => {
    const start = initialState();
    expect(reduce(start, { type: 'design/setPoints', points: square, closed: false }).design.closed).toBe(false);
    const refused = reduce(start, { type: 'design/setPoints', points: [[0, 0], [1, 1]], closed: false });
    expect(refused.design).toBe(start.design);
    expect(lastNotice(refused)).toMatch(/^the points were not set: an open curve with this scheme needs at least \d+ control points \(at most 5000\), got 2$/);
  });

  it('refuses a bad point by its number, changing nothing', () => {
    const start = initialState();
    const refused = reduce(start, { type: 'design/setPoints', points: [[0, 0], [1, 0], [Number.NaN, 1]] });
    expect(refused.design).toBe(start.design);
    expect(refused.history).toBe(start.history);
    expect(lastNotice(refused)).toMatch(/^the points were not set: point 3: /);
  });

  it('keeps the selection when it still exists, else drops it to the last point', () => {
    const selected = run(initialState(), [{ type: 'selection/select', index: 4 }]);
    expect(reduce(selected, { type: 'design/setPoints', points: square }).selected).toBe(3);
  });
});

describe('design/movePointTo', () => {
  const indices = fc.integer({ min: 0, max: 4 });

  it('is a permutation that puts the moved point at its new place, as one undo step', () => {
    fc.assert(
      fc.property(indices, indices, (from, to) => {
        const start = deepFreeze(initialState());
        const next = reduce(start, { type: 'design/movePointTo', from, to });
        const points = start.design.points;
        expect(next.design.points[to]).toBe(points[from]);
        expect([...next.design.points].sort()).toEqual([...points].sort());
        expect(reduce(next, { type: 'history/undo' }).design).toBe(start.design);
        expect(next.history.past.length).toBe(from === to ? 0 : 1);
      }),
    );
  });

  it('carries the selection along with the points', () => {
    fc.assert(
      fc.property(indices, indices, indices, (from, to, selected) => {
        const start = run(initialState(), [{ type: 'selection/select', index: selected }]);
        const next = reduce(start, { type: 'design/movePointTo', from, to });
        expect(next.design.points[next.selected!]).toBe(start.design.points[selected]);
        expect(indexAfterMove(selected, from, to)).toBe(next.selected);
      }),
    );
  });

  it('refuses indices out of range', () => {
    const start = initialState();
    expect(lastNotice(reduce(start, { type: 'design/movePointTo', from: 0, to: 5 }))).toBe('position 5 does not exist: the design has points 0 to 4');
  });
});
