import type { Autosave } from './autosave';
import { currentExtras } from './link/link';
import type { HashWriter } from './hashWriter';
import type { AppState } from './types';

/**
 * Runs a callback when the page is idle (the app waits for an idle period with no frame due, with a time-out
 * so that it surely runs): a history.replaceState of a long link takes milliseconds, and in the short idle
 * time between two frames it would hold up the next one.
 */
export type WhenIdle = (callback: () => void) => void;

export interface DesignWritesOptions {
  readonly hashWriter: HashWriter;
  readonly autosave: Pick<Autosave, 'save' | 'flush'>;
  readonly whenIdle: WhenIdle;
  /** The state the page opened with: its design is not written again. */
  readonly initial: AppState;
  /** Least time between two writes, so that a burst of edits costs one write, not one per edit. */
  readonly intervalMs?: number;
  readonly setTimeout?: (callback: () => void, ms: number) => void;
  readonly now?: () => number;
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
  const { hashWriter, autosave, whenIdle, initial, intervalMs = 250 } = options;
  const later = options.setTimeout ?? ((callback: () => void, ms: number) => void setTimeout(callback, ms));
  const now = options.now ?? Date.now;
  let pending: AppState | null = null;
  // When the design waiting to be written was made: the autosave dates it by its edit, not by its write, which an
  // idle period may hold back until after another tab's newer edit.
  let editedAt = 0;
  // Between asking for a write and the write, and for intervalMs after it: later updates only replace `pending`.
  let idleAsked = false;
  // What the page opened with is what the link or the autosave already hold.
  let writtenDesign = initial.design;
  let writtenLink = linkKey(initial);

  function writeNow(state: AppState): void {
    pending = null;
    const link = linkKey(state);
    // Both written now, in this idle callback: their own timers would write in a task of their choosing.
    if (state.design !== writtenDesign || link !== writtenLink) {
      hashWriter.update(state.design, currentExtras(state));
      hashWriter.flush();
    }
    if (state.design !== writtenDesign) {
      autosave.save(state.design, editedAt);
      autosave.flush();
    }
    writtenDesign = state.design;
    writtenLink = link;
    later(() => {
      idleAsked = false;
      if (pending !== null && pending.history.gestureStart === null) ask();
    }, intervalMs);
  }

  function write(): void {
    // A gesture that began since the write was asked for asks again when it ends.
    if (pending === null || pending.history.gestureStart !== null) idleAsked = false;
    else writeNow(pending);
  }

  function ask(): void {
    idleAsked = true;
    whenIdle(write);
  }

  return {
    update(state) {
      if (state.design === writtenDesign && linkKey(state) === writtenLink) {
        pending = null;
        return;
      }
      if (state.design !== (pending?.design ?? writtenDesign)) editedAt = now();
      pending = state;
      if (state.history.gestureStart !== null || idleAsked) return;
      ask();
    },
    flush() {
      // On pagehide even a running gesture's state is written: nothing is lost.
      if (pending !== null) writeNow(pending);
      hashWriter.flush();
      autosave.flush();
    },
  };
}
