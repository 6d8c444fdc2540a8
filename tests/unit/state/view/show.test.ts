import { describe, expect, it } from 'vitest';
import { initialState } from '../../../../src/state/defaults';
import { parseLink, stateLink } from '../../../../src/state/link/link';
import { POINT_CAUSE } from '../../../../src/state/controlCause';
import { reduce } from '../../../../src/state/reducer';
import { figureSubject, shownViews } from '../../../../src/state/view/show';
import type { Action, AppState } from '../../../../src/state/types';
import { presentGrid } from '../../../../src/ui/modes/presentGrid';
import { slideAfter } from '../../../../src/ui/modes/presentSlides';

const run = (state: AppState, ...actions: Action[]): AppState => actions.reduce(reduce, state);

describe('the Show choice of presentation mode', () => {
  it('defaults to what the figure is about: masks and φ for Figs. 4 and 5, S f for Fig. 7, the curve otherwise', () => {
    expect(figureSubject('pitolli-4')).toEqual(['mask', 'phi']);
    expect(figureSubject('pitolli-5')).toEqual(['mask', 'phi']);
    expect(figureSubject('pitolli-7')).toEqual(['sf']);
    expect(figureSubject('pitolli-1')).toEqual(['curve', 'sf']);
    expect(figureSubject('pitolli-6')).toEqual(['curve']);
    expect(figureSubject(null)).toEqual(['curve']);
    const state = run(initialState(), { type: 'figures/open', figure: 'pitolli-4' });
    expect(shownViews(state)).toEqual(['mask', 'phi']);
    expect(shownViews(run(state, { type: 'view/set', view: { show: ['curve'] } }))).toEqual(['curve']);
  });

  it('goes into the link as show=… and comes back from it, in screen order; an unknown view is named', () => {
    const state = run(initialState(), { type: 'view/set', view: { show: ['curve', 'phi'] } });
    expect(stateLink(state)).toMatch(/&show=curve,phi$/);
    const read = parseLink('#fig=pitolli-1&show=sf,curve');
    expect(read.ok && read.extras.show).toEqual(['curve', 'sf']);
    const bad = parseLink('#fig=pitolli-1&show=curve,bbasis');
    expect(bad.ok).toBe(false);
    expect(!bad.ok && bad.error).toContain("'bbasis'");
  });

  it('steps through the figures as slides, round the ends', () => {
    expect(slideAfter(null, 1)).toBe('pitolli-1');
    expect(slideAfter('pitolli-1', 1)).toBe('pitolli-2');
    expect(slideAfter('pitolli-1', -1)).toBe('gpp-2');
    expect(slideAfter('gpp-2', 1)).toBe('pitolli-1');
  });

  it('gives every chosen view an area of its own, and the two sides a column each', () => {
    const one = presentGrid(['mask', 'phi'], false, true);
    expect(one.areas).toBe('"l-mask l-phi bar" "l-mask l-phi l-ctl" "fig fig l-ctl"');
    const two = presentGrid(['curve', 'sf'], true, true);
    expect(two.areas).toBe('"fig bar bar" "fig l-curve r-curve" "fig l-sf r-sf" "fig l-cap r-cap" "fig l-ctl r-ctl"');
    expect(two.rows.split(' minmax').length).toBe(3);
  });
});

describe('errors about a control', () => {
  it('go when the same control next succeeds, and only then', () => {
    const failed = run(initialState(), { type: 'notices/notify', kind: 'error', text: 'x was not changed: type a number', cause: POINT_CAUSE });
    expect(failed.notices).toHaveLength(1);
    const other = run(failed, { type: 'view/setShowLevels', show: true });
    expect(other.notices).toHaveLength(1);
    const moved = run(other, { type: 'design/movePoint', index: 0, point: [0.1, 0.2] });
    expect(moved.notices).toEqual([]);
  });

  it('from a slider are replaced by its next error and cleared by its next valid value', () => {
    const bad = run(initialState(), { type: 'design/setParam', name: 'h', value: -5 }, { type: 'design/setParam', name: 'h', value: -6 });
    expect(bad.notices.filter((n) => n.kind === 'error')).toHaveLength(1);
    expect(run(bad, { type: 'design/setParam', name: 'N', value: 3 }).notices.filter((n) => n.kind === 'error')).toHaveLength(1);
    expect(run(bad, { type: 'design/setParam', name: 'h', value: 0.25 }).notices.filter((n) => n.kind === 'error')).toEqual([]);
  });
});
