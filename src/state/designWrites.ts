import type { Autosave } from './autosave';
import { linkExtras } from './figures/link';
import type { HashWriter } from './hashWriter';
import type { AppState } from './types';

/** Runs a callback when the page is idle (requestIdleCallback, with a time-out so that it surely runs). */
export type WhenIdle = (callback: () => void) => void;

export interface DesignWrites {
  /** Notes the state; its link and autosave are written after the gesture, when the page is idle. */
  update(state: AppState): void;
  /** Writes what waits now (on pagehide). */
  flush(): void;
}

/**
 * Keeps the share link and the autosave in step with the store without costing a frame: nothing is written
 * while a gesture (a drag, a slider drag) runs, and otherwise only from an idle callback, never from an input's
 * task. An unchanged design and link are not written again.
 */
export function createDesignWrites(hashWriter: HashWriter, autosave: Autosave, whenIdle: WhenIdle): DesignWrites {
  let pending: AppState | null = null;
  let idleAsked = false;
  let writtenDesign: AppState['design'] | null = null;
  let writtenLink = '';

  function write(): void {
    idleAsked = false;
    const state = pending;
    pending = null;
    if (state === null) return;
    const extras = linkExtras(state);
    const link = `${extras.figure}|${extras.sweep?.join(',')}`;
    if (state.design !== writtenDesign || link !== writtenLink) hashWriter.update(state.design, extras);
    if (state.design !== writtenDesign) autosave.save(state.design);
    writtenDesign = state.design;
    writtenLink = link;
  }

  return {
    update(state) {
      pending = state;
      if (state.history.gestureStart !== null || idleAsked) return;
      idleAsked = true;
      whenIdle(write);
    },
    flush() {
      write();
      hashWriter.flush();
      autosave.flush();
    },
  };
}
