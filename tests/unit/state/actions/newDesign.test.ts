import { describe, expect, it } from 'vitest';
import { defaultDesign, initialState, PI_C } from '../../../../src/state/defaults';
import { reduce } from '../../../../src/state/reducer';
import type { Action, AppState } from '../../../../src/state/types';

// The notice New gives, in English (the catalog's change.newDefault), written out here independently of it.
const NEW_DESIGN_NOTICE = 'New design: the polygon Π_c with Pitolli h = 0.5, N = 2, M = 3 (Undo goes back).';

const run = (state: AppState, ...actions: Action[]): AppState => actions.reduce(reduce, state);

describe('New design', () => {
  it('starts from Π_c with the default scheme in one editor, as one undo step', () => {
    const busy = run(initialState(), { type: 'figures/open', figure: 'pitolli-6' }, { type: 'design/movePoint', index: 0, point: [0.2, 0.1] }, { type: 'lessons/pin', scheme: { family: 'bspline', N: 3, M: 2 }, label: 'N = 3' });
    const fresh = run(busy, { type: 'design/new' });
    expect(fresh.design.points).toEqual(PI_C);
    expect(fresh.design.scheme).toEqual({ family: 'pitolli', h: 0.5, N: 2, M: 3 });
    expect(fresh.design.compare).toBeUndefined();
    expect(fresh.history.past).toHaveLength(busy.history.past.length + 1);
    expect(fresh.teach.lessons).toMatchObject({ figure: null, pins: [], overlays: [], sweep: null });
    expect(fresh.compare.teach.lessons.overlays).toEqual([]);
    expect(fresh.notices.at(-1)?.text).toBe(NEW_DESIGN_NOTICE);
    const undone = run(fresh, { type: 'history/undo' });
    expect(undone.design).toEqual(busy.design);
    expect(run(undone, { type: 'history/redo' }).design).toEqual(defaultDesign);
  });
});
