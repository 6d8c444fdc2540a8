import { describe, expect, it } from 'vitest';
import { initialState } from '../../../../src/state/defaults';
import { reduce } from '../../../../src/state/reducer';
import { panelTeach, panelViews, panelViewsFrom } from '../../../../src/state/teach/panelViews';
import type { Action, AppState } from '../../../../src/state/types';

const run = (state: AppState, ...actions: Action[]): AppState => actions.reduce(reduce, state);
const M2 = { family: 'pitolli', h: 0.75, N: 2, M: 2 };
const M3 = { family: 'pitolli', h: 0.75, N: 2, M: 3 };

describe('the panels of a figure', () => {
  it('give the right editor of Fig. 6 side by side the overlays of the right part opened alone', () => {
    const side = run(initialState(), { type: 'figures/open', figure: 'pitolli-6' });
    const alone = run(initialState(), { type: 'figures/open', figure: 'pitolli-6', part: 1 });
    expect(side.design.compare).toEqual(M3);
    expect(alone.design.compare).toBeUndefined();
    const right = panelTeach(side, 'right')!;
    expect(right.lessons.overlays.map((o) => o.label)).toEqual(['h = 0.75', 'h = 0.5', 'h = 0.25', 'h = 1 (B-spline b₂,₃)']);
    expect(right.lessons.overlays).toEqual(alone.teach.lessons.overlays);
    expect(right.lessons.overlays.every((o) => o.scheme.family === 'bspline' || (o.scheme.family === 'pitolli' && o.scheme.M === 3))).toBe(true);
    expect(side.teach.lessons.overlays.every((o) => o.scheme.family === 'bspline' || (o.scheme.family === 'pitolli' && o.scheme.M === 2))).toBe(true);
  });

  it('give the right editor of Fig. 3 its two iterations, and open Figs. 2 and 3 on their last captioned level', () => {
    const fig3 = run(initialState(), { type: 'figures/open', figure: 'pitolli-3' });
    for (const iterations of [fig3.teach.lessons.iterations, panelTeach(fig3, 'right')!.lessons.iterations]) {
      expect(iterations).toMatchObject({ shown: true, level: 2, last: 2 });
    }
    const fig2 = run(initialState(), { type: 'figures/open', figure: 'pitolli-2' });
    expect(fig2.teach.lessons.iterations).toMatchObject({ shown: true, level: 3, last: 3 });
  });

  it('draw S f of each side’s own schemes in Fig. 7, as the panels’ subject', () => {
    const side = run(initialState(), { type: 'figures/open', figure: 'pitolli-7' });
    const right = panelTeach(side, 'right')!;
    expect(right.analysis.functionMode).toBe(true);
    expect(right.analysis.compare?.schemes).toEqual([{ family: 'pitolli', h: 0.5, N: 2, M: 3 }]);
    expect(side.teach.analysis.compare?.schemes).toEqual([{ family: 'pitolli', h: 0.5, N: 2, M: 2 }, { family: 'bspline', N: 2, M: 2 }]);
    expect(panelViews(side, 'left')).toEqual(['sf']);
    expect(panelViews(side, 'right')).toEqual(['sf']);
  });

  it('empty the right panel when the figure or side by side goes', () => {
    const side = run(initialState(), { type: 'figures/open', figure: 'pitolli-6' });
    const closed = run(side, { type: 'lessons/showFigure', figure: null });
    expect(panelTeach(closed, 'right')!.lessons.overlays).toEqual([]);
    const single = run(side, { type: 'design/setCompare', scheme: null });
    expect(panelTeach(single, 'right')).toBeNull();
    expect(single.compare.teach.lessons.overlays).toEqual([]);
    expect(panelViews(single, 'right')).toEqual([]);
  });

  it('keep the right panel’s teaching actions apart from the left’s', () => {
    const side = run(initialState(), { type: 'figures/open', figure: 'pitolli-3' });
    const stepped = run(side, { type: 'compare/teach', action: { type: 'lessons/setLevel', level: 0 } });
    expect(stepped.compare.teach.lessons.iterations.level).toBe(0);
    expect(stepped.teach.lessons.iterations.level).toBe(2);
  });

  it('step Undo and Redo through the parts of a figure as one history', () => {
    const side = run(initialState(), { type: 'figures/open', figure: 'pitolli-6' });
    const right = run(side, { type: 'figures/open', figure: 'pitolli-6', part: 1 });
    expect(right.teach.lessons).toMatchObject({ figure: 'pitolli-6', part: 1 });
    expect(right.design.scheme).toEqual(M3);
    const undone = run(right, { type: 'history/undo' });
    expect(undone.teach.lessons).toMatchObject({ figure: 'pitolli-6', part: 0 });
    expect(undone.design.scheme).toEqual(M2);
    expect(undone.design.compare).toEqual(M3);
    expect(panelTeach(undone, 'right')!.lessons.overlays).toHaveLength(4);
    const redone = run(undone, { type: 'history/redo' });
    expect(redone.teach.lessons).toMatchObject({ figure: 'pitolli-6', part: 1 });
    expect(redone.design.compare).toBeUndefined();
    const back = run(redone, { type: 'history/undo' }, { type: 'history/undo' });
    expect(back.teach.lessons.figure).toBeNull();
    expect(back.design).toEqual(initialState().design);
  });

  it('read a list of views, dropping unknown ones and repeats', () => {
    expect(panelViewsFrom(['sf', 'mask', 'sf', 'nope'])).toEqual(['sf', 'mask']);
    expect(panelViewsFrom([])).toEqual(['curve']);
    const shown = run(initialState(), { type: 'lessons/showViews', views: ['phi', 'curve'] });
    expect(panelViews(shown, 'left')).toEqual(['phi', 'curve']);
  });
});
