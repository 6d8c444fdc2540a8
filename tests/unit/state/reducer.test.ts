import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { defaultDesign, initialState, PI_C } from '../../../src/state/defaults';
import { designsEqual } from '../../../src/state/design';
import { MAX_HISTORY, MAX_POINTS } from '../../../src/core/budgets';
import { reduce } from '../../../src/state/reducer';
import type { Action, AppState, Design } from '../../../src/state/types';
import { deepFreeze } from './arbitraries';

const run = (state: AppState, actions: readonly Action[]): AppState => actions.reduce(reduce, state);
const lastNotice = (state: AppState) => state.notices[state.notices.length - 1]?.text ?? '';
const open = (design: Design = defaultDesign): AppState => initialState({ ...design, closed: false });

describe('defaults', () => {
  it('start from the paper’s polygon Π_c with the exact 2/3, and Pitolli h = 0.5, N = 2, M = 3', () => {
    expect(PI_C).toEqual([[0, 0], [1, 0], [0.5, 2 / 3], [1, 1], [0, 1]]);
    expect(defaultDesign).toEqual({ scheme: { family: 'pitolli', h: 0.5, N: 2, M: 3 }, points: PI_C, closed: true, ends: 'free', level: 'auto' });
    expect(initialState().history).toEqual({ past: [], future: [], gestureStart: null });
  });
});

describe('reduce: design actions', () => {
  it('rounds moved and inserted points to 1e-4, writing −0 as 0', () => {
    const s = run(initialState(), [
      { type: 'design/movePoint', index: 0, point: [0.123456, -0.00004] },
      { type: 'design/insertPoint', index: 1, point: [1 / 3, 2 / 3] },
    ]);
    expect(s.design.points[0]).toEqual([0.1235, 0]);
    expect(Object.is(s.design.points[0]![1], 0)).toBe(true);
    expect(s.design.points[1]).toEqual([0.3333, 0.6667]);
    expect(String(s.design.points[1]![1])).toBe('0.6667');
  });

  it('keeps loaded points exactly as they are', () => {
    const design: Design = { ...defaultDesign, points: [[1 / 3, Math.PI], [0, 0]] };
    expect(reduce(initialState(), { type: 'design/load', design }).design.points).toEqual([[1 / 3, Math.PI], [0, 0]]);
  });

  it('refuses bad indices, bad points and too many points with a notice, leaving the design', () => {
    const start = initialState();
    const cases: [Action, RegExp][] = [
      [{ type: 'design/movePoint', index: 5, point: [0, 0] }, /point 5 does not exist: the design has points 0 to 4/],
      [{ type: 'design/movePoint', index: 1.5, point: [0, 0] }, /point 1.5 does not exist/],
      [{ type: 'design/movePoint', index: 0, point: [Number.NaN, 0] }, /finite/],
      [{ type: 'design/insertPoint', index: 0, point: [2e6, 0] }, /at most 1e6/],
      [{ type: 'design/insertPoint', index: 6, point: [0, 0] }, /insertion index 6 does not exist/],
      [{ type: 'design/deletePoint', index: -1 }, /point -1 does not exist/],
      [{ type: 'design/setParam', name: 'N', value: 13 }, /^N must be a whole number from 2 to 12; 13 is too large$/],
      [{ type: 'design/setParam', name: 'm', value: 3 }, /has no parameter m/],
      [{ type: 'design/setScheme', scheme: { family: 'gpp', m: 3, h: 1 } }, /h must be greater than m − 1 = 2/],
      [{ type: 'design/setLevel', level: 13 }, /level must be 'auto' or a whole number from 0 to 12/],
      [{ type: 'design/load', design: { ...defaultDesign, points: [] } }, /the design was not loaded: points: a closed curve needs at least 2 control points \(at most 5000\), got 0/],
    ];
    for (const [action, message] of cases) {
      const next = reduce(start, action);
      expect(next.design).toBe(start.design);
      expect(next.history).toBe(start.history);
      expect(lastNotice(next)).toMatch(message);
    }
  });

  it(`refuses a point beyond ${MAX_POINTS}`, () => {
    const points = Array.from({ length: MAX_POINTS }, (_, i) => [i, 0] as const);
    const full = initialState({ ...defaultDesign, points });
    const next = reduce(full, { type: 'design/insertPoint', index: 0, point: [0, 1] });
    expect(next.design.points).toHaveLength(MAX_POINTS);
    expect(lastNotice(next)).toBe(`a design can have at most ${MAX_POINTS} points`);
  });

  it('refuses to delete below the minimum: 2 closed, L = N + 1 = 3 open for Pitolli N = 2', () => {
    const closed = initialState({ ...defaultDesign, points: [[0, 0], [1, 0]] });
    expect(lastNotice(reduce(closed, { type: 'design/deletePoint', index: 0 }))).toMatch(/needs at least 2 control points/);
    const openThree = open({ ...defaultDesign, points: [[0, 0], [1, 0], [1, 1]] });
    const next = reduce(openThree, { type: 'design/deletePoint', index: 0 });
    expect(next.design.points).toHaveLength(3);
    expect(lastNotice(next)).toMatch(/an open curve with this scheme needs at least 3 control points/);
  });

  it('refuses to open a closed curve or raise N when the points would not make one whole span', () => {
    const two = initialState({ ...defaultDesign, points: [[0, 0], [1, 0]] });
    expect(lastNotice(reduce(two, { type: 'design/setClosed', closed: false }))).toMatch(/needs at least 3/);
    const openFive = open();
    expect(lastNotice(reduce(openFive, { type: 'design/setParam', name: 'N', value: 5 }))).toMatch(/needs at least 6/);
    expect(reduce(openFive, { type: 'design/setParam', name: 'N', value: 4 }).design.scheme).toMatchObject({ N: 4 });
  });

  it('raises GPP h just above the new bound when m grows, and says so', () => {
    const s = initialState({ ...defaultDesign, scheme: { family: 'gpp', m: 2, h: 1.5 } });
    const next = reduce(s, { type: 'design/setParam', name: 'm', value: 4 });
    expect(next.design.scheme).toEqual({ family: 'gpp', m: 4, h: 3.01 });
    expect(next.notices.at(-1)).toMatchObject({ kind: 'info', text: 'h raised to 3.01 to stay above m − 1 = 3' });
    const l = initialState({ ...defaultDesign, scheme: { family: 'gpp', m: 4, h: 4, l: 2 } });
    const raised = reduce(l, { type: 'design/setParam', name: 'l', value: 6 }).design.scheme;
    // h > m − 2 + log2(1 + 2^5) = 2 + log2 33 ≈ 7.044.
    expect(raised).toEqual({ family: 'gpp', m: 4, h: 7.05, l: 6 });
  });

  it('switches scheme keeping the curve: Pitolli M = 2, h = 0.5 becomes GPP h = m + 1', () => {
    const s = initialState({ ...defaultDesign, scheme: { family: 'pitolli', h: 0.5, N: 3, M: 2 } });
    expect(reduce(s, { type: 'design/chooseScheme', choice: 'gpp' }).design.scheme).toEqual({ family: 'gpp', m: 3, h: 4 });
  });

  it('keeps the selection on the same point after an insert before it and a delete', () => {
    let s = reduce(initialState(), { type: 'selection/select', index: 3 });
    s = reduce(s, { type: 'design/insertPoint', index: 1, point: [2, 2] });
    expect(s.selected).toBe(1);
    s = reduce(reduce(s, { type: 'selection/select', index: 4 }), { type: 'design/deletePoint', index: 0 });
    expect(s.selected).toBe(3);
    s = reduce(s, { type: 'design/deletePoint', index: 4 });
    expect(s.design.points).toHaveLength(4);
    expect(s.selected).toBe(3);
  });

  it('keeps the last 5 notices, with increasing ids', () => {
    const s = run(initialState(), Array.from({ length: 7 }, (_, i) => ({ type: 'notices/notify', kind: 'info', text: `n${i}` }) as const));
    expect(s.notices.map((n) => n.text)).toEqual(['n2', 'n3', 'n4', 'n5', 'n6']);
    const ids = s.notices.map((n) => n.id);
    expect(ids).toEqual([...ids].sort((a, b) => a - b));
    expect(new Set(ids).size).toBe(5);
    expect(reduce(s, { type: 'notices/dismiss', id: ids[0]! }).notices).toHaveLength(4);
  });

  it('returns the same state for an action that changes nothing', () => {
    const s = initialState();
    expect(reduce(s, { type: 'design/setEnds', ends: 'free' })).toBe(s);
    expect(reduce(s, { type: 'design/chooseScheme', choice: 'pitolli' })).toBe(s);
    expect(reduce(s, { type: 'history/undo' })).toBe(s);
    expect(reduce(s, { type: 'history/gestureCommit' })).toBe(s);
  });
});

describe('reduce: history', () => {
  const drag = (index: number, path: readonly (readonly [number, number])[]): Action[] => [
    { type: 'history/gestureBegin' },
    ...path.map((point) => ({ type: 'design/movePoint', index, point }) as const),
    { type: 'history/gestureCommit' },
  ];

  it('records one entry per gesture, however many moves it has', () => {
    const s = run(initialState(), drag(0, [[0.1, 0], [0.2, 0], [0.3, 0.1]]));
    expect(s.history.past).toHaveLength(1);
    expect(s.history.past[0]).toBe(defaultDesign);
    expect(reduce(s, { type: 'history/undo' }).design).toBe(defaultDesign);
  });

  it('records a slider drag of a parameter as one entry', () => {
    const values = [0.6, 0.7, 0.8].map((value) => ({ type: 'design/setParam', name: 'h', value }) as const);
    const s = run(initialState(), [{ type: 'history/gestureBegin' }, ...values, { type: 'history/gestureCommit' }]);
    expect(s.history.past).toHaveLength(1);
    expect(s.design.scheme).toMatchObject({ h: 0.8 });
  });

  it('records nothing for a gesture that changed nothing', () => {
    expect(run(initialState(), drag(0, [[0.5, 0.5], [0, 0]])).history.past).toHaveLength(0);
  });

  it('restores the gesture’s start on Escape and records nothing', () => {
    const s = run(initialState(), [{ type: 'history/gestureBegin' }, { type: 'design/movePoint', index: 2, point: [9, 9] }, { type: 'history/gestureCancel' }]);
    expect(s.design).toBe(defaultDesign);
    expect(s.history).toEqual({ past: [], future: [], gestureStart: null });
  });

  it('records each keyboard move and each discrete change outside a gesture', () => {
    const s = run(initialState(), [
      { type: 'design/movePoint', index: 0, point: [0, 0.01] },
      { type: 'design/movePoint', index: 0, point: [0, 0.02] },
      { type: 'design/setEnds', ends: 'interpolate' },
      { type: 'design/setLevel', level: 3 },
      { type: 'design/setClosed', closed: false },
    ]);
    expect(s.history.past).toHaveLength(5);
  });

  it('survives a scheme change: undo goes back through it to earlier point edits', () => {
    const s = run(initialState(), [
      { type: 'design/movePoint', index: 0, point: [0.5, 0.5] },
      { type: 'design/chooseScheme', choice: 'bspline' },
      { type: 'design/setParam', name: 'N', value: 3 },
    ]);
    const back1 = reduce(s, { type: 'history/undo' });
    expect(back1.design.scheme).toEqual({ family: 'bspline', N: 2, M: 3 });
    const back2 = reduce(back1, { type: 'history/undo' });
    expect(back2.design.scheme).toEqual(defaultDesign.scheme);
    expect(back2.design.points[0]).toEqual([0.5, 0.5]);
    expect(reduce(back2, { type: 'history/undo' }).design).toBe(defaultDesign);
  });

  it('redoes what was undone, and a new change clears the redo list', () => {
    const s = run(initialState(), [{ type: 'design/setLevel', level: 2 }, { type: 'design/setLevel', level: 4 }, { type: 'history/undo' }]);
    expect(s.design.level).toBe(2);
    expect(reduce(s, { type: 'history/redo' }).design.level).toBe(4);
    expect(reduce(s, { type: 'design/setEnds', ends: 'interpolate' }).history.future).toHaveLength(0);
  });

  it(`keeps at most ${MAX_HISTORY} entries, dropping the oldest`, () => {
    const actions = Array.from({ length: MAX_HISTORY + 20 }, (_, i) => ({ type: 'design/movePoint', index: 0, point: [i + 1, 0] }) as const);
    const s = run(initialState(), actions);
    expect(s.history.past).toHaveLength(MAX_HISTORY);
    expect(s.history.past[0]!.points[0]).toEqual([20, 0]);
  });

  const actionArb: fc.Arbitrary<Action[]> = fc.oneof(
    fc.record({ i: fc.nat(6), x: fc.double({ min: -5, max: 5, noNaN: true }) }).map(({ i, x }) => [{ type: 'design/movePoint', index: i, point: [x, -x] }] as Action[]),
    fc.record({ i: fc.nat(6), x: fc.double({ min: -5, max: 5, noNaN: true }) }).map(({ i, x }) => drag(i, [[x, 1], [1, x]])),
    fc.record({ i: fc.nat(6), x: fc.double({ min: -5, max: 5, noNaN: true }) }).map(({ i, x }) => [{ type: 'design/insertPoint', index: i, point: [x, x] }] as Action[]),
    fc.nat(6).map((i) => [{ type: 'design/deletePoint', index: i }] as Action[]),
    fc.constantFrom<Action['type']>('history/undo', 'history/redo').map((type) => [{ type }] as Action[]),
    fc.constantFrom('bspline', 'pitolli', 'gpp', 'gpp-l').map((choice) => [{ type: 'design/chooseScheme', choice }] as Action[]),
    fc.record({ name: fc.constantFrom('h', 'N', 'M', 'm', 'l'), value: fc.double({ min: -1, max: 13, noNaN: true }) }).map((a) => [{ type: 'design/setParam', ...a }] as Action[]),
    fc.boolean().map((closed) => [{ type: 'design/setClosed', closed }] as Action[]),
    fc.oneof(fc.constant('auto' as const), fc.nat(14)).map((level) => [{ type: 'design/setLevel', level }] as Action[]),
    fc.nat(7).map((i) => [{ type: 'selection/select', index: i }] as Action[]),
    fc.constant([{ type: 'history/gestureBegin' }, { type: 'design/movePoint', index: 1, point: [7, 7] }, { type: 'history/gestureCancel' }] as Action[]),
  );

  it('never mutates its input state or action, and keeps the selection valid (property)', () => {
    fc.assert(
      fc.property(fc.array(actionArb, { maxLength: 30 }), (groups) => {
        let s = deepFreeze(initialState());
        for (const action of groups.flat()) {
          s = deepFreeze(reduce(s, deepFreeze(action)));
          expect(s.selected === null || (s.selected >= 0 && s.selected < s.design.points.length)).toBe(true);
          expect(s.notices.length).toBeLessThanOrEqual(5);
        }
      }),
      { numRuns: 150 },
    );
  });

  it('undoing everything gives back the start design, redoing as many steps the end design (property)', () => {
    fc.assert(
      fc.property(fc.array(actionArb, { maxLength: 30 }), (groups) => {
        const end = run(initialState(), groups.flat());
        let s = end;
        while (s.history.past.length > 0) s = reduce(s, { type: 'history/undo' });
        expect(designsEqual(s.design, defaultDesign)).toBe(true);
        for (let i = 0; i < end.history.past.length; i++) s = reduce(s, { type: 'history/redo' });
        expect(designsEqual(s.design, end.design)).toBe(true);
      }),
      { numRuns: 150 },
    );
  });
});
