import { describe, expect, it } from 'vitest';
import { initialState } from '../../../../src/state/defaults';
import { reduce } from '../../../../src/state/reducer';
import { pointsFromPath } from '../../../../src/state/points/text';
import type { Action, AppState } from '../../../../src/state/types';

const run = (state: AppState, actions: readonly Action[]): AppState => actions.reduce(reduce, state);
const lastNotice = (state: AppState) => state.notices[state.notices.length - 1]?.text ?? '';

/** A circle of radius 10 about (10, 10) in two arcs, then a straight triangle: two subpaths, y from 0 to 10 (mirrored in that range, the centre is (10, 0)). */
const D = 'M 0 10 A 10 10 0 0 1 20 10 A 10 10 0 0 1 0 10 Z M 30 0 l 5 0 l 0 5 z';

function imported() {
  const result = pointsFromPath(D);
  if (!result.ok || !('path' in result)) throw new Error('not a path');
  return result.path;
}

describe('points/fitPolygon', () => {
  it('fits the chosen subpath under the current scheme as one undo step, and reports an error it can show', () => {
    const start = run(initialState(), [{ type: 'designer/importPath', path: imported() }]);
    expect(start.design).toBe(initialState().design);
    const fitted = reduce(start, { type: 'points/fitPolygon', n: 12 });
    expect(fitted.design.points).toHaveLength(12);
    expect(fitted.design.closed).toBe(true);
    expect(fitted.design.scheme).toEqual(start.design.scheme);
    // Every control point of a fit to a circle of radius 10 lies outside it, and not far.
    for (const [x, y] of fitted.design.points) expect(Math.hypot(x - 10, y)).toBeGreaterThan(10);
    for (const [x, y] of fitted.design.points) expect(Math.hypot(x - 10, y)).toBeLessThan(12);
    const report = fitted.designer.fit!;
    expect(report).toMatchObject({ n: 12, subpath: 0, points: fitted.design.points });
    expect(report.maxError).toBeGreaterThan(0);
    expect(report.maxError).toBeLessThan(0.2);
    expect(fitted.history.past).toEqual([start.design]);
    expect(reduce(fitted, { type: 'history/undo' }).design).toBe(start.design);
  });

  it('fits another subpath once chosen, and refuses without a path or with a bad count', () => {
    const start = run(initialState(), [{ type: 'designer/importPath', path: imported() }, { type: 'designer/chooseSubpath', index: 1 }]);
    expect(start.designer.imported!.chosen).toBe(1);
    const fitted = reduce(start, { type: 'points/fitPolygon', n: 6 });
    expect(fitted.designer.fit!.subpath).toBe(1);
    const none = reduce(initialState(), { type: 'points/fitPolygon', n: 6 });
    expect(none.design).toBe(initialState().design);
    expect(lastNotice(none)).toMatch(/^The control polygon was not fitted: there is no imported path/);
    expect(lastNotice(reduce(start, { type: 'points/fitPolygon', n: 1 }))).toMatch(/from 2 to 200, got 1/);
    expect(reduce(start, { type: 'designer/forgetPath' }).designer.imported).toBeNull();
  });
});
