import type { Autosave } from './autosave';
import { currentExtras } from './hash';
import type { HashWriter } from './hashWriter';
import type { AppState } from './types';

/** Runs a callback when the page is idle (requestIdleCallback, with a time-out so that it surely runs). */
export type WhenIdle = (callback: () => void) => void;

export interface DesignWritesOptions {
  readonly hashWriter: HashWriter;
  readonly autosave: Pick<Autosave, 'save' | 'flush'>;
  readonly whenIdle: WhenIdle;
  /** The state the page opened with: its design is not written again. */
  readonly initial: AppState;
}

export interface DesignWrites {
  /** Notes the state; its link and autosave are written after the gesture, when the page is idle. */
  update(state: AppState): void;
  /** Writes what waits now (on pagehide). */
  flush(): void;
}

/** The view keys of the link, as text: equal texts, equal links. */
function linkKey(state: AppState): string {
  return JSON.stringify(currentExtras(state));
}

/**
 * Keeps the share link and the autosave in step with the store without costing a frame: nothing is written
 * while a gesture (a drag, a slider drag) runs, and otherwise only from an idle callback, never from an input's
 * task. An unchanged design and link are not written again.
 */
export function createDesignWrites(options: DesignWritesOptions): DesignWrites {
  const { hashWriter, autosave, whenIdle, initial } = options;
  let pending: AppState | null = null;
  let idleAsked = false;
  // What the page opened with is what the link or the autosave already hold.
  let writtenDesign = initial.design;
  let writtenLink = linkKey(initial);

  function write(): void {
    idleAsked = false;
    const state = pending;
    pending = null;
    if (state === null) return;
    const link = linkKey(state);
    if (state.design !== writtenDesign || link !== writtenLink) hashWriter.update(state.design, currentExtras(state));
    if (state.design !== writtenDesign) autosave.save(state.design);
    writtenDesign = state.design;
    writtenLink = link;
  }

  return {
    update(state) {
      if (state.design === writtenDesign && linkKey(state) === writtenLink) {
        pending = null;
        return;
      }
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
