import { describe, expect, it } from 'vitest';
import { initialState } from '../../../../src/state/defaults';
import { sweepOverlays } from '../../../../src/state/figures/sweep';
import { schemeError } from '../../../../src/state/params';
import { reduce } from '../../../../src/state/reducer';
import { OVERLAYS_CAUSE } from '../../../../src/state/teach/lifecycle';
import type { Action, AppState, Design } from '../../../../src/state/types';

const run = (state: AppState, ...actions: Action[]): AppState => actions.reduce(reduce, state);
const pitolli = (h: number, N: number, M: number) => ({ family: 'pitolli', h, N, M }) as const;
const square: Design = { scheme: pitolli(0.5, 3, 2), points: [[0, 0], [2, 0], [2, 2], [0, 2]], closed: true, ends: 'free', level: 'auto' };

/** Every swept scheme of the state passes the app's own validation. */
function sweepIsValid(state: AppState): boolean {
  const { sweep } = state.teach.lessons;
  return sweep === null || sweepOverlays(state.design.scheme, sweep).every((spec) => schemeError(spec.scheme) === null);
}

const lifecycleNotices = (state: AppState) => state.notices.filter((n) => n.cause === OVERLAYS_CAUSE);

describe('overlays belong to their design (keepOverlaysTrue)', () => {
  it('a sweep of Pitolli h carried into GPP and back stays valid, with one notice however often the scheme switches', () => {
    let state = run(initialState(), { type: 'lessons/setSweep', sweep: [0.75, 0.5, 0.25, 1] });
    for (let k = 0; k < 3; k++) {
      state = run(state, { type: 'design/chooseScheme', choice: 'gpp' });
      expect(sweepIsValid(state)).toBe(true);
      expect(state.teach.lessons.sweep).not.toBeNull();
      state = run(state, { type: 'design/chooseScheme', choice: 'pitolli' });
      expect(sweepIsValid(state)).toBe(true);
    }
    expect(lifecycleNotices(state)).toHaveLength(1);
    expect(state.notices.filter((n) => n.kind !== 'info')).toEqual([]);
  });

  it('carries a Pitolli M = 2 sweep over to GPP (m, h) as the same masks, h_GPP = m − log2 h', () => {
    const state = run(initialState(square), { type: 'lessons/setSweep', sweep: [0.5, 0.25, 1] }, { type: 'design/chooseScheme', choice: 'gpp' });
    expect(state.design.scheme).toEqual({ family: 'gpp', m: 3, h: 4 });
    expect(state.teach.lessons.sweep).toEqual([4, 5, 3]);
    expect(lifecycleNotices(state)[0]?.text).toMatch(/carried over as h = 4, 5, 3/);
  });

  it('stops a sweep when the scheme becomes a B-spline, and says so', () => {
    const state = run(initialState(), { type: 'lessons/setSweep', sweep: [0.75, 0.5] }, { type: 'design/chooseScheme', choice: 'bspline' });
    expect(state.teach.lessons.sweep).toBeNull();
    expect(lifecycleNotices(state)[0]?.text).toMatch(/sweep of h stopped: a B-spline has no h/);
  });

  it('keeps the sweep when the parameters change within the family and every h stays valid', () => {
    const state = run(initialState(), { type: 'lessons/setSweep', sweep: [0.75, 0.5] }, { type: 'design/setParam', name: 'N', value: 4 });
    expect(state.teach.lessons.sweep).toEqual([0.75, 0.5]);
    expect(lifecycleNotices(state)).toEqual([]);
  });

  it('an imported design ends the figure, the pins and the sweep of the previous one, in one notice', () => {
    let state = run(initialState(), { type: 'figures/open', figure: 'pitolli-4' });
    state = run(state, { type: 'lessons/pin', scheme: pitolli(0.3, 2, 2), label: 'h = 0.3' }, { type: 'lessons/setSweep', sweep: [0.5] });
    const before = state.notices.length;
    state = run(state, { type: 'design/load', design: square, source: "'square.json'" });
    const { lessons } = state.teach;
    expect([lessons.figure, lessons.overlays, lessons.pins, lessons.sweep, lessons.computed]).toEqual([null, [], [], null, []]);
    expect(state.notices.length).toBeLessThanOrEqual(before + 1);
    expect(lifecycleNotices(state)).toHaveLength(1);
    expect(lifecycleNotices(state)[0]!.text).toBe(
      "Opened 'square.json' (Undo goes back): Pitolli Fig. 4 was closed, 1 pin removed, the sweep of h stopped, as they belonged to the previous design.",
    );
  });

  it('an imported design with nothing to remove says only that it was opened', () => {
    const state = run(initialState(), { type: 'design/load', design: square, source: "'square.json'" });
    expect(state.notices.map((n) => n.text)).toEqual(["Opened 'square.json' (Undo goes back)."]);
  });

  it('Undo back past a figure closes it (caption, overlays, S f schemes); Redo opens it again', () => {
    const start = run(initialState(), { type: 'design/setParam', name: 'h', value: 0.3 });
    const opened = run(start, { type: 'figures/open', figure: 'pitolli-7' });
    expect(opened.teach.lessons.figure).toBe('pitolli-7');
    const edited = run(opened, { type: 'design/movePoint', index: 0, point: [0.1, 0] });
    // Undoing the edit keeps the figure: its design is still the current one.
    expect(run(edited, { type: 'history/undo' }).teach.lessons.figure).toBe('pitolli-7');
    const undone = run(edited, { type: 'history/undo' }, { type: 'history/undo' });
    expect(undone.design.scheme).toEqual(pitolli(0.3, 2, 3));
    expect(undone.teach.lessons).toMatchObject({ figure: null, overlays: [], computed: [] });
    expect(undone.teach.analysis.compare).toBeNull();
    expect(lifecycleNotices(undone)[0]?.text).toMatch(/Pitolli Fig\. 7 was closed: Undo went back/);
    const redone = run(undone, { type: 'history/redo' });
    expect(redone.teach.lessons.figure).toBe('pitolli-7');
    expect(redone.teach.analysis.compare?.schemes).toHaveLength(2);
  });

  it('opening another figure replaces the first without a word, but removes the pins with one notice', () => {
    let state = run(initialState(), { type: 'figures/open', figure: 'pitolli-4' }, { type: 'lessons/pin', scheme: pitolli(0.3, 2, 2), label: 'x' });
    state = run(state, { type: 'figures/open', figure: 'pitolli-5' });
    expect(state.teach.lessons.figure).toBe('pitolli-5');
    expect(state.teach.lessons.pins).toEqual([]);
    expect(lifecycleNotices(state).map((n) => n.text)).toEqual(['A new design was opened: 1 pin removed, as they belonged to the previous design.']);
  });

  it('a change of family closes a figure of another family; a change of h keeps it', () => {
    const opened = run(initialState(), { type: 'figures/open', figure: 'pitolli-6' });
    expect(run(opened, { type: 'design/setParam', name: 'h', value: 0.6 }).teach.lessons.figure).toBe('pitolli-6');
    const switched = run(opened, { type: 'design/chooseScheme', choice: 'bspline' });
    expect(switched.teach.lessons.figure).toBeNull();
    expect(lifecycleNotices(switched)[0]?.text).toMatch(/Pitolli Fig\. 6 was closed: it shows the Pitolli scheme/);
  });

  it('pins stay across edits, scheme switches and undo: they are drawn on the current polygon', () => {
    let state = run(initialState(), { type: 'lessons/pin', scheme: pitolli(0.5, 2, 3), label: 'x' });
    state = run(state, { type: 'design/movePoint', index: 1, point: [1.2, 0] }, { type: 'design/chooseScheme', choice: 'bspline' }, { type: 'history/undo' }, { type: 'history/undo' });
    expect(state.teach.lessons.pins).toHaveLength(1);
  });
});

describe('scheme memory', () => {
  it('switching the scheme and back restores h, N and M', () => {
    let state = run(initialState(square), { type: 'design/setParam', name: 'h', value: 0.3 }, { type: 'design/setParam', name: 'N', value: 4 });
    state = run(state, { type: 'design/chooseScheme', choice: 'bspline' }, { type: 'design/setParam', name: 'N', value: 5 });
    state = run(state, { type: 'design/chooseScheme', choice: 'gpp-l' }, { type: 'design/chooseScheme', choice: 'pitolli' });
    expect(state.design.scheme).toEqual(pitolli(0.3, 4, 2));
    expect(run(state, { type: 'design/chooseScheme', choice: 'bspline' }).design.scheme).toEqual({ family: 'bspline', N: 5, M: 2 });
  });
});

describe('notices', () => {
  it('a repeated notice is shown once, and resolving its cause removes it', () => {
    const warn: Action = { type: 'notices/notify', kind: 'warning', text: 'The overlays could not be computed: x', cause: 'overlays' };
    const state = run(initialState(), warn, warn, { type: 'notices/notify', kind: 'warning', text: 'The overlays could not be computed: y', cause: 'overlays' });
    expect(state.notices.map((n) => n.text)).toEqual(['The overlays could not be computed: y']);
    expect(run(state, { type: 'notices/resolve', cause: 'overlays' }).notices).toEqual([]);
    const plain: Action = { type: 'notices/notify', kind: 'error', text: 'same' };
    expect(run(initialState(), plain, plain, plain).notices).toHaveLength(1);
  });
});
