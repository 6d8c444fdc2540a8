import { describe, expect, it } from 'vitest';
import { initialState } from '../../../../src/state/defaults';
import { reduce } from '../../../../src/state/reducer';
import { fitRequest, type FitPolygonAction } from '../../../../src/state/actions/fitPolygon';
import { pointsFromPath } from '../../../../src/state/points/text';
import type { Action, AppState, Point } from '../../../../src/state/types';
import { runFitRequest } from '../../../../src/worker/fit/fitJobs';

const run = (state: AppState, actions: readonly Action[]): AppState => actions.reduce(reduce, state);
const lastNotice = (state: AppState) => state.notices[state.notices.length - 1]?.text ?? '';

/** A circle of radius 10 about (10, 10) in two arcs, then a straight triangle: two subpaths, y from 0 to 10 (mirrored in that range, the centre is (10, 0)). */
const D = 'M 0 10 A 10 10 0 0 1 20 10 A 10 10 0 0 1 0 10 Z M 30 0 l 5 0 l 0 5 z';

function imported() {
  const result = pointsFromPath(D);
  if (!result.ok || !('path' in result)) throw new Error('not a path');
  return result.path;
}

/** What the panel does: the request from the state, the fit as the worker runs it, the action with its outcome. */
function fitted(state: AppState, n: number): FitPolygonAction {
  const request = fitRequest(state.design, state.designer.imported, n);
  if ('error' in request) return { type: 'points/fitPolygon', n, subpath: state.designer.imported?.chosen ?? -1, outcome: { ok: false, error: request.error } };
  const response = runFitRequest({ id: 1, kind: 'fit', input: request.input });
  const outcome = response.ok
    ? { ok: true as const, points: Array.from({ length: n }, (_, j): Point => [response.output.points[2 * j]!, response.output.points[2 * j + 1]!]), iterations: response.output.iterations, maxError: response.output.maxError }
    : { ok: false as const, error: response.error };
  return { type: 'points/fitPolygon', n, subpath: request.subpath, outcome };
}

describe('points/fitPolygon', () => {
  it('fits the chosen subpath under the current scheme as one undo step, and reports an error it can show', () => {
    const start = run(initialState(), [{ type: 'designer/importPath', path: imported() }]);
    expect(start.design).toBe(initialState().design);
    const after = reduce(start, fitted(start, 12));
    expect(after.design.points).toHaveLength(12);
    expect(after.design.closed).toBe(true);
    expect(after.design.scheme).toEqual(start.design.scheme);
    // Every control point of a fit to a circle of radius 10 lies outside it, and not far.
    for (const [x, y] of after.design.points) expect(Math.hypot(x - 10, y)).toBeGreaterThan(10);
    for (const [x, y] of after.design.points) expect(Math.hypot(x - 10, y)).toBeLessThan(12);
    const report = after.designer.fit!;
    expect(report).toMatchObject({ n: 12, subpath: 0, points: after.design.points });
    expect(report.maxError).toBeGreaterThan(0);
    expect(report.maxError).toBeLessThan(0.2);
    expect(after.history.past).toEqual([start.design]);
    expect(reduce(after, { type: 'history/undo' }).design).toBe(start.design);
  });

  it('fits another subpath once chosen, and refuses without a path, with a bad count, or for a subpath no longer chosen', () => {
    const start = run(initialState(), [{ type: 'designer/importPath', path: imported() }, { type: 'designer/chooseSubpath', index: 1 }]);
    expect(start.designer.imported!.chosen).toBe(1);
    expect(reduce(start, fitted(start, 6)).designer.fit!.subpath).toBe(1);
    const none = reduce(initialState(), fitted(initialState(), 6));
    expect(none.design).toBe(initialState().design);
    expect(lastNotice(none)).toMatch(/^The control polygon was not fitted: there is no imported path/);
    expect(lastNotice(reduce(start, fitted(start, 1)))).toMatch(/^The control polygon was not fitted: .*from 2 to 200, got 1/);
    // A fit that arrives after another subpath was chosen changes nothing.
    const late = fitted(start, 6);
    const moved = reduce(start, { type: 'designer/chooseSubpath', index: 0 });
    expect(reduce(moved, late).design).toBe(moved.design);
    expect(reduce(start, { type: 'designer/forgetPath' }).designer.imported).toBeNull();
  });
});
