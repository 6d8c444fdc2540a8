import { reduce } from './reducer';
import type { Action, AppState } from './types';

export type Listener = (state: AppState) => void;

/** The one place the app state lives: actions go in through dispatch, listeners hear about each change. */
export interface Store {
  getState(): AppState;
  /** Runs the reducer and tells the listeners; throws if called from inside a reducer or a listener. */
  dispatch(action: Action): void;
  /** Calls the listener after every dispatch that changed the state; returns the function that stops it. */
  subscribe(listener: Listener): () => void;
}

/**
 * A store around a pure reducer; a dispatch that returns the same state object notifies no one. Like Redux's
 * createStore it enforces its own invariant: a reducer must not dispatch, and here a listener must not either,
 * so that every listener sees every state in order. A listener that wants an action schedules it (a frame, a timer).
 */
export function createStore(initial: AppState, reducer: (state: AppState, action: Action) => AppState = reduce): Store {
  let state = initial;
  const listeners = new Set<Listener>();
  let phase: 'idle' | 'reducing' | 'notifying' = 'idle';
  return {
    getState: () => state,
    dispatch(action) {
      if (phase === 'reducing') throw new Error(`Reducers may not dispatch actions (dispatched '${action.type}').`);
      if (phase === 'notifying') {
        throw new Error(`Listeners may not dispatch actions (dispatched '${action.type}'): schedule it for after the dispatch instead.`);
      }
      phase = 'reducing';
      let next: AppState;
      try {
        next = reducer(state, action);
      } finally {
        phase = 'idle';
      }
      if (next === state) return;
      state = next;
      phase = 'notifying';
      try {
        // A copy, so that a listener that unsubscribes (or subscribes) while being called changes no one else's turn.
        for (const listener of [...listeners]) listener(state);
      } finally {
        phase = 'idle';
      }
    },
    subscribe(listener) {
      // A wrapper, so that the same function subscribed twice is called twice and removed one at a time.
      const entry: Listener = (s) => listener(s);
      listeners.add(entry);
      return () => {
        listeners.delete(entry);
      };
    },
  };
}
