import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { defaultDesign, initialState } from '../../../src/state/defaults';
import { formatLink } from '../../../src/state/link/link';
import { createHashWriter } from '../../../src/state/hashWriter';
import { createStore } from '../../../src/state/store';
import type { Design } from '../../../src/state/types';

describe('createStore', () => {
  it('calls listeners once per dispatch that changed the state, and not after unsubscribing', () => {
    const store = createStore(initialState());
    const calls: number[] = [];
    const stop = store.subscribe((state) => calls.push(state.design.points.length));
    store.dispatch({ type: 'design/insertPoint', index: 0, point: [2, 2] });
    store.dispatch({ type: 'design/setEnds', ends: 'free' });
    expect(calls).toEqual([6]);
    stop();
    store.dispatch({ type: 'design/deletePoint', index: 0 });
    expect(calls).toEqual([6]);
    expect(store.getState().design.points).toHaveLength(5);
  });

  it('refuses a dispatch from inside the reducer with a clear error, and keeps working afterwards', () => {
    let store: ReturnType<typeof createStore> | null = null;
    store = createStore(initialState(), (state, action) => {
      if (action.type === 'history/undo') store!.dispatch({ type: 'history/redo' });
      return { ...state, showLevels: !state.showLevels };
    });
    expect(() => store.dispatch({ type: 'history/undo' })).toThrow("Reducers may not dispatch actions (dispatched 'history/redo').");
    expect(store.getState().showLevels).toBe(false);
    store.dispatch({ type: 'history/redo' });
    expect(store.getState().showLevels).toBe(true);
  });

  it('refuses a dispatch from inside a listener with a clear error; the first change stands and later dispatches work', () => {
    const store = createStore(initialState());
    const seen: number[] = [];
    const stop = store.subscribe(() => store.dispatch({ type: 'view/setShowLevels', show: false }));
    store.subscribe((state) => seen.push(state.design.points.length));
    expect(() => store.dispatch({ type: 'view/setShowLevels', show: true })).toThrow(/Listeners may not dispatch actions \(dispatched 'view\/setShowLevels'\)/);
    expect(store.getState().showLevels).toBe(true);
    stop();
    store.dispatch({ type: 'design/insertPoint', index: 0, point: [2, 2] });
    expect(seen).toEqual([6]);
  });

  it('uses the reducer it is given', () => {
    const start = initialState();
    const store = createStore(start, (state) => ({ ...state, showLevels: !state.showLevels }));
    store.dispatch({ type: 'history/undo' });
    expect(store.getState().showLevels).toBe(true);
  });
});

describe('createHashWriter', () => {
  beforeEach(() => vi.useFakeTimers());
  afterEach(() => vi.useRealTimers());
  const at = (x: number): Design => ({ ...defaultDesign, points: [[x, 0], [1, 1]] });

  it('writes the figure and sweep keys with the design, and rewrites the link when only they change', () => {
    const written: string[] = [];
    const writer = createHashWriter((hash) => written.push(hash), 250);
    writer.update(at(1));
    vi.advanceTimersByTime(250);
    writer.update(at(1), { fig: 'pitolli-4', sweep: [0.75, 0.5] });
    vi.advanceTimersByTime(250);
    expect(written).toEqual([formatLink(at(1)), formatLink(at(1), { fig: 'pitolli-4', sweep: [0.75, 0.5] })]);
    expect(written[1]).toContain('&fig=pitolli-4&sweep=0.75,0.5');
  });

  it('writes the first change at once, then at most once per throttleMs with the newest design', () => {
    const written: string[] = [];
    const writer = createHashWriter((hash) => written.push(hash), 250);
    writer.update(at(1));
    writer.update(at(2));
    writer.update(at(3));
    expect(written).toEqual([formatLink(at(1))]);
    vi.advanceTimersByTime(250);
    expect(written).toEqual([formatLink(at(1)), formatLink(at(3))]);
    vi.advanceTimersByTime(1000);
    expect(written).toHaveLength(2);
  });

  it('never writes an unchanged link, and flush writes a waiting one now', () => {
    const written: string[] = [];
    const writer = createHashWriter((hash) => written.push(hash));
    writer.update(at(1));
    vi.advanceTimersByTime(300);
    writer.update(at(1));
    expect(written).toHaveLength(1);
    writer.update(at(2));
    writer.update(at(4));
    writer.flush();
    expect(written).toEqual([formatLink(at(1)), formatLink(at(2)), formatLink(at(4))]);
  });
});
