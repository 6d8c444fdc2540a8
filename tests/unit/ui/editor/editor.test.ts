import { afterEach, describe, expect, it } from 'vitest';
import type { Design } from '../../../../src/state/types';
import { initialState } from '../../../../src/state/defaults';
import { createStore } from '../../../../src/state/store';
import { createEditor } from '../../../../src/ui/editor/editor';
import { frameOf } from '../frames';
import { key, layOutSvgAtOrigin, mount, pointer, unmount } from '../mount';

const square: Design = {
  scheme: { family: 'bspline', N: 3, M: 2 }, points: [[0, 0], [1, 0], [1, 1], [0, 1]], closed: true, ends: 'free', level: 'auto',
};

/** The pointer targets of the control points, in point order. */
const handles = (root: HTMLElement): SVGCircleElement[] => [...root.querySelectorAll<SVGCircleElement>('[data-index]')].filter((n) => n.tagName.toLowerCase() === 'circle');

layOutSvgAtOrigin();
afterEach(unmount);

describe('the curve editor', () => {
  it('draws one handle per control point and the limit curve of the frame it is given', () => {
    const { root, show } = mount((r, dispatch) => createEditor(r, dispatch), square);
    show(frameOf(square));
    expect(new Set(handles(root).map((h) => h.getAttribute('data-index')))).toEqual(new Set(['0', '1', '2', '3']));
    const d = root.querySelector('path.curve')?.getAttribute('d') ?? '';
    // A closed curve at level 3 of four points: 4 · 2³ vertices, as M … L … Z.
    expect(d.match(/[ML]/g)?.length).toBe(32);
    expect(d.trim().endsWith('Z')).toBe(true);
  });

  it('moves a focused point with the arrow keys, one undo step per press', () => {
    const { root, store } = mount((r, dispatch) => createEditor(r, dispatch), square);
    const handle = handles(root).find((h) => h.getAttribute('data-index') === '1')!;
    handle.focus();
    const before = store.getState().history.past.length;
    key(handle, 'ArrowUp');
    key(handle, 'ArrowUp');
    const [x, y] = store.getState().design.points[1]!;
    expect(x).toBe(1);
    expect(y).toBeGreaterThan(0);
    expect(store.getState().history.past.length).toBe(before + 2);
  });

  it('gives the focus to a point inserted with Insert, even when no frame was drawn between the focus and the key', () => {
    const root = document.createElement('div');
    document.body.append(root);
    const store = createStore(initialState(square));
    // As in the app, the store's changes are drawn in a later frame, not at once.
    const editor = createEditor(root, (action) => store.dispatch(action));
    editor.render(store.getState(), null);
    const second = handles(root).find((h) => h.getAttribute('data-index') === '1')!;
    second.focus();
    expect(store.getState().selected).toBe(1);
    key(second, 'Insert');
    expect(store.getState().design.points).toHaveLength(5);
    editor.render(store.getState(), null);
    expect(document.activeElement?.getAttribute('data-index')).toBe('2');
    key(document.activeElement!, 'Insert');
    editor.render(store.getState(), null);
    expect(store.getState().design.points).toHaveLength(6);
    expect(document.activeElement?.getAttribute('data-index')).toBe('3');
  });

  it('makes a pointer drag one undo step that Escape can abandon', () => {
    let editor: ReturnType<typeof createEditor> | undefined;
    const { root, store } = mount((r, dispatch) => (editor = createEditor(r, dispatch)), square);
    editor!.fit();
    const perUnit = editor!.pixelsPerUnit();
    expect(perUnit).toBeGreaterThan(10);
    const handle = handles(root).find((h) => h.getAttribute('data-index') === '2')!;
    const start = store.getState().design;
    pointer(handle, 'pointerdown', { x: 100, y: 100 });
    pointer(handle, 'pointermove', { x: 130, y: 100 });
    pointer(handle, 'pointermove', { x: 160, y: 100 });
    const moved = store.getState().design.points[2]!;
    expect(moved[0]).toBeCloseTo(1 + 60 / perUnit, 3);
    expect(moved[1]).toBeCloseTo(1, 12);
    key(handle, 'Escape');
    expect(store.getState().design).toBe(start);
    pointer(handle, 'pointerdown', { x: 100, y: 100 });
    pointer(handle, 'pointermove', { x: 100, y: 140 });
    pointer(handle, 'pointerup', { x: 100, y: 140 });
    // Screen y points down, the drawing's y up.
    expect(store.getState().design.points[2]![1]).toBeCloseTo(1 - 40 / perUnit, 3);
    expect(store.getState().history.past.length).toBe(1);
    expect(store.getState().history.past[0]).toBe(start);
  });
});
