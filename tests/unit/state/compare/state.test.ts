import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createCompareSide, defaultCompareScheme, primaryDesign } from '../../../../src/state/compare/side';
import { defaultDesign, initialState } from '../../../../src/state/defaults';
import { designsEqual } from '../../../../src/state/design';
import { planFrame, samePlan } from '../../../../src/state/planFrame';
import { schemeError } from '../../../../src/state/params';
import { reduce } from '../../../../src/state/reducer';
import type { Action, AppState, Scheme } from '../../../../src/state/types';
import type { FrameResult } from '../../../../src/worker/protocol';
import { deepFreeze, schemeArb } from '../arbitraries';

const run = (state: AppState, actions: readonly Action[]): AppState => actions.reduce(reduce, state);
const lastNotice = (state: AppState) => state.notices[state.notices.length - 1]?.text ?? '';
const BSPLINE: Scheme = { family: 'bspline', N: 2, M: 3 };
const comparing = (scheme: Scheme = BSPLINE): AppState => reduce(initialState(), { type: 'design/setCompare', scheme });
const VIEW = { pixelsPerUnit: 400 };

describe('design/setCompare', () => {
  it('turns side by side on as one undo step, and off again as another', () => {
    const on = comparing();
    expect(on.design.compare).toEqual(BSPLINE);
    expect(on.design.scheme).toBe(defaultDesign.scheme);
    expect(on.history.past).toEqual([defaultDesign]);
    const off = reduce(on, { type: 'design/setCompare', scheme: null });
    expect(off.design).not.toHaveProperty('compare');
    expect(designsEqual(off.design, defaultDesign)).toBe(true);
    expect(reduce(off, { type: 'history/undo' }).design.compare).toEqual(BSPLINE);
    expect(reduce(reduce(on, { type: 'history/undo' }), { type: 'history/redo' }).design.compare).toEqual(BSPLINE);
  });

  it('refuses a second scheme that cannot draw the polygon, and says it is the right editor’s', () => {
    const start = initialState({ ...defaultDesign, closed: false, points: [[0, 0], [1, 0], [1, 1]] });
    const next = reduce(start, { type: 'design/setCompare', scheme: { family: 'bspline', N: 4, M: 2 } });
    expect(next.design).toBe(start.design);
    expect(lastNotice(next)).toBe('Right editor: an open curve with this scheme needs at least 5 control points (at most 5000), got 3');
    expect(lastNotice(reduce(start, { type: 'design/setCompare', scheme: { family: 'bspline', N: 2, M: 9 } }))).toBe('Right editor: M must be a whole number from 2 to 5; 9 is too large');
  });

  it('opens beside every scheme with a valid scheme of the papers (fast-check)', () => {
    fc.assert(fc.property(schemeArb, (scheme) => schemeError(defaultCompareScheme(scheme)) === null));
    expect(defaultCompareScheme({ family: 'pitolli', h: 0.5, N: 2, M: 3 })).toEqual({ family: 'bspline', N: 2, M: 3 });
    expect(defaultCompareScheme({ family: 'bspline', N: 3, M: 2 })).toEqual({ family: 'pitolli', h: 0.5, N: 3, M: 2 });
  });
});

describe('scheme actions of the two editors', () => {
  it('change only their own scheme', () => {
    const on = comparing();
    const right = run(on, [{ type: 'design/setParam', name: 'N', value: 4, side: 'compare' }, { type: 'design/chooseScheme', choice: 'pitolli', side: 'compare' }]);
    expect(right.design.scheme).toBe(on.design.scheme);
    expect(right.design.compare).toEqual({ family: 'pitolli', h: 1, N: 4, M: 3 });
    const left = run(on, [{ type: 'design/setParam', name: 'h', value: 0.25 }, { type: 'design/setScheme', scheme: { family: 'bspline', N: 5, M: 2 } }]);
    expect(left.design.compare).toBe(on.design.compare);
    expect(left.design.scheme).toEqual({ family: 'bspline', N: 5, M: 2 });
    expect(run(on, [{ type: 'design/setScheme', scheme: { family: 'bspline', N: 3, M: 2 }, side: 'compare' }]).design.compare).toEqual({ family: 'bspline', N: 3, M: 2 });
  });

  it('refuse the right editor’s bad values with a notice that names it', () => {
    const on = comparing();
    const next = reduce(on, { type: 'design/setParam', name: 'N', value: 13, side: 'compare' });
    expect(next.design).toBe(on.design);
    expect(lastNotice(next)).toBe('Right editor: N must be a whole number from 0 to 12; 13 is too large');
    expect(lastNotice(reduce(on, { type: 'design/setParam', name: 'h', value: 0.5, side: 'compare' }))).toBe('Right editor: this scheme has no parameter h');
    expect(lastNotice(reduce(initialState(), { type: 'design/setParam', name: 'N', value: 3, side: 'compare' }))).toBe('there is no right editor: turn on Compare first');
  });

  it('make a slider drag on the right editor one undo step', () => {
    const on = comparing({ family: 'pitolli', h: 0.5, N: 2, M: 3 });
    const dragged = run(on, [
      { type: 'history/gestureBegin' },
      ...[0.6, 0.7, 0.8].map((value): Action => ({ type: 'design/setParam', name: 'h', value, side: 'compare' })),
      { type: 'history/gestureCommit' },
    ]);
    expect(dragged.design.compare).toEqual({ family: 'pitolli', h: 0.8, N: 2, M: 3 });
    expect(dragged.history.past.length).toBe(on.history.past.length + 1);
    expect(reduce(dragged, { type: 'history/undo' }).design).toBe(on.design);
  });

  it('share the polygon: a moved point is moved for both, and a deletion must leave enough points for both', () => {
    const on = comparing({ family: 'bspline', N: 5, M: 2 });
    const moved = reduce(on, { type: 'design/movePoint', index: 2, point: [0.5, 0.25] });
    expect(moved.design.points[2]).toEqual([0.5, 0.25]);
    expect(moved.design.compare).toBe(on.design.compare);
    // Open, the degree-5 B-spline needs a whole span, six points; the left scheme would draw the five.
    const open = run(on, [{ type: 'design/setClosed', closed: false }]);
    expect(lastNotice(open)).toBe('Right editor: an open curve with this scheme needs at least 6 control points (at most 5000), got 5');
    expect(open.design.closed).toBe(true);
  });
});

describe('undo and redo side by side (fast-check)', () => {
  const sideArb = fc.constantFrom<'primary' | 'compare'>('primary', 'compare');
  const actionArb: fc.Arbitrary<Action> = fc.oneof(
    fc.record({ type: fc.constant('design/setParam' as const), name: fc.constantFrom('h' as const, 'N' as const, 'M' as const), value: fc.integer({ min: 0, max: 4 }), side: sideArb }),
    fc.record({ type: fc.constant('design/chooseScheme' as const), choice: fc.constantFrom('bspline' as const, 'pitolli' as const, 'gpp' as const), side: sideArb }),
    fc.record({ type: fc.constant('design/setCompare' as const), scheme: fc.option(schemeArb, { nil: null }) }),
    fc.record({ type: fc.constant('design/movePoint' as const), index: fc.integer({ min: 0, max: 4 }), point: fc.tuple(fc.integer({ min: -9, max: 9 }), fc.integer({ min: -9, max: 9 })) }),
  );

  it('undo everything gives back the design it started from, and redo everything the design it reached', () => {
    fc.assert(
      fc.property(fc.array(actionArb, { maxLength: 12 }), (actions) => {
        const start = deepFreeze(initialState());
        const end = run(start, actions);
        let back = end;
        for (let i = 0; i < end.history.past.length; i++) back = reduce(back, { type: 'history/undo' });
        expect(designsEqual(back.design, start.design)).toBe(true);
        let forward = back;
        for (let i = 0; i < end.history.past.length; i++) forward = reduce(forward, { type: 'history/redo' });
        expect(designsEqual(forward.design, end.design)).toBe(true);
      }),
    );
  });
});

describe('the two editors’ frames', () => {
  const result = (id: number, warning?: string): FrameResult => ({ id, warning }) as unknown as FrameResult;

  it('are kept apart: the right editor’s frame actions change only state.compare, and their notices name it', () => {
    const on = comparing();
    const received = reduce(on, { type: 'compare/frameReceived', result: result(1, 'Interpolated ends are not available here') });
    expect(received.compare.frame.result?.id).toBe(1);
    expect(received.frame).toBe(on.frame);
    expect(lastNotice(received)).toBe('Right editor: Interpolated ends are not available here');
    const failed = reduce(received, { type: 'compare/frameFailed', error: 'The computation stopped', restarted: false });
    expect(failed.compare.frame.result).toBeNull();
    expect(failed.compare.frame.error).toBe('Right editor: The computation stopped');
    expect(failed.frame).toBe(on.frame);
  });

  it('ask for nothing new on one side when only the other side’s scheme changed', () => {
    const side = createCompareSide();
    const on = comparing();
    const primary = planFrame(on, VIEW, null);
    const right = planFrame(side(on)!, VIEW, null);
    const leftChanged = reduce(on, { type: 'design/setParam', name: 'h', value: 0.25 });
    const rightChanged = reduce(on, { type: 'design/setParam', name: 'N', value: 3, side: 'compare' });
    expect(samePlan(planFrame(rightChanged, VIEW, null), primary)).toBe(true);
    expect(samePlan(planFrame(side(leftChanged)!, VIEW, null), right)).toBe(true);
    expect(samePlan(planFrame(leftChanged, VIEW, null), primary)).toBe(false);
    expect(samePlan(planFrame(side(rightChanged)!, VIEW, null), right)).toBe(false);
    expect(planFrame(on, VIEW, null)?.design).not.toHaveProperty('compare');
  });

  it('draw the right editor from its own design and frame, the same object for the same state', () => {
    const side = createCompareSide();
    const on = reduce(comparing(), { type: 'compare/frameReceived', result: result(7) });
    const drawn = side(on)!;
    expect(drawn.design.scheme).toEqual(BSPLINE);
    expect(drawn.design.points).toBe(on.design.points);
    expect(drawn.frame.result?.id).toBe(7);
    expect(side(on)).toBe(drawn);
    expect(side(initialState())).toBeNull();
    expect(primaryDesign(on.design)).toEqual(defaultDesign);
  });
});
