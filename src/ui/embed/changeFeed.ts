import type { Store } from '../../state/store';
import type { AppState } from '../../state/types';

/** Fewest milliseconds between two change reports: a host hears a slider's steps, not every input. */
export const CHANGE_INTERVAL_MS = 100;

/**
 * Calls `report` after each committed change of the design or of the open figure, at most every
 * CHANGE_INTERVAL_MS (the last change of a burst is always reported), and never during a gesture: a drag or a
 * slider drag is reported once, when it ends. `key` tells two reports apart, so that an undone-and-redone
 * nothing is not reported.
 */
export function createChangeFeed(store: Store, report: (state: AppState) => void, key: (state: AppState) => string, intervalMs = CHANGE_INTERVAL_MS): { stop(): void } {
  let reported = key(store.getState());
  let last = -Infinity;
  let timer: ReturnType<typeof setTimeout> | null = null;
  let seen = { design: store.getState().design, lessons: store.getState().teach.lessons };

  const send = (): void => {
    timer = null;
    const state = store.getState();
    if (state.history.gestureStart !== null) return;
    const now = key(state);
    if (now === reported) return;
    reported = now;
    last = performance.now();
    report(state);
  };
  let gesture = false;
  const unsubscribe = store.subscribe((state) => {
    const changed = state.design !== seen.design || state.teach.lessons !== seen.lessons;
    seen = { design: state.design, lessons: state.teach.lessons };
    // The end of a gesture changes no design, only the history: it is what a drag's report waits for.
    const ended = gesture && state.history.gestureStart === null;
    gesture = state.history.gestureStart !== null;
    if (gesture || !(changed || ended) || timer !== null) return;
    timer = setTimeout(send, Math.max(0, last + intervalMs - performance.now()));
  });
  return {
    stop() {
      unsubscribe();
      if (timer !== null) clearTimeout(timer);
    },
  };
}
