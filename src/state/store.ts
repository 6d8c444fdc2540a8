import { reduce } from './reducer';
import type { Action, AppState } from './types';

export type Listener = (state: AppState) => void;

/** The one place the app state lives: actions go in through dispatch, listeners hear about each change. */
export interface Store {
  getState(): AppState;
  dispatch(action: Action): void;
  /** Calls the listener after every dispatch that changed the state; returns the function that stops it. */
  subscribe(listener: Listener): () => void;
}

/** A store around a pure reducer; a dispatch that returns the same state object notifies no one. */
export function createStore(initial: AppState, reducer: (state: AppState, action: Action) => AppState = reduce): Store {
  let state = initial;
  const listeners = new Set<Listener>();
  return {
    getState: () => state,
    dispatch(action) {
      const next = reducer(state, action);
      if (next === state) return;
      state = next;
      // A copy, so that a listener that unsubscribes (or subscribes) while being called changes no one else's turn.
      for (const listener of [...listeners]) listener(state);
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
