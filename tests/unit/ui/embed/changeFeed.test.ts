import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { initialState } from '../../../../src/state/defaults';
import { stateLink } from '../../../../src/state/link/link';
import { createStore } from '../../../../src/state/store';
import type { AppState } from '../../../../src/state/types';
import { createChangeFeed } from '../../../../src/ui/embed/changeFeed';

describe('the change feed (ripplet:changed, the element’s change event)', () => {
  beforeEach(() => {
    vi.useFakeTimers();
  });
  afterEach(() => {
    vi.useRealTimers();
  });

  const start = () => {
    const store = createStore(initialState());
    const heard: AppState[] = [];
    createChangeFeed(store, (state) => heard.push(state), stateLink, 100);
    return { store, heard };
  };

  it('reports a committed change, and a burst of them at most every 100 ms, the last one always', () => {
    const { store, heard } = start();
    store.dispatch({ type: 'design/setParam', name: 'h', value: 0.25 });
    vi.advanceTimersByTime(0);
    expect(heard.map((s) => s.design.scheme)).toMatchObject([{ h: 0.25 }]);
    // Ten slider steps 10 ms apart: one report 100 ms after the first report, with the last value.
    for (let i = 1; i <= 10; i++) {
      store.dispatch({ type: 'design/setParam', name: 'h', value: 0.25 + i / 100 });
      vi.advanceTimersByTime(10);
    }
    expect(heard).toHaveLength(2);
    vi.advanceTimersByTime(200);
    expect(heard).toHaveLength(2);
    expect(heard[1]!.design.scheme).toMatchObject({ h: 0.35 });
  });

  it('says nothing during a drag, and once when it ends', () => {
    const { store, heard } = start();
    store.dispatch({ type: 'history/gestureBegin' });
    for (let i = 1; i <= 20; i++) {
      store.dispatch({ type: 'design/movePoint', index: 0, point: [i / 10, 0] });
      vi.advanceTimersByTime(50);
    }
    expect(heard).toEqual([]);
    store.dispatch({ type: 'history/gestureCommit' });
    vi.advanceTimersByTime(200);
    expect(heard).toHaveLength(1);
    expect(heard[0]!.design.points[0]).toEqual([2, 0]);
  });

  it('does not report a change that an undo took back before it was due, nor a drag that ended where it began', () => {
    const { store, heard } = start();
    store.dispatch({ type: 'design/setParam', name: 'h', value: 0.25 });
    vi.advanceTimersByTime(0);
    store.dispatch({ type: 'design/setParam', name: 'h', value: 0.3 });
    store.dispatch({ type: 'history/undo' });
    vi.advanceTimersByTime(200);
    expect(heard).toHaveLength(1);
    const at = store.getState().design.points[0]!;
    store.dispatch({ type: 'history/gestureBegin' });
    store.dispatch({ type: 'design/movePoint', index: 0, point: [9, 9] });
    store.dispatch({ type: 'design/movePoint', index: 0, point: at });
    store.dispatch({ type: 'history/gestureCommit' });
    vi.advanceTimersByTime(200);
    expect(heard).toHaveLength(1);
  });
});
