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
  /** Edits are written once none has come for this long, so that a burst of edits costs one write. */
  readonly quietMs?: number;
  /** ...but no later than this after the first edit not yet written, so that a long burst is still saved. */
  readonly maxWaitMs?: number;
  readonly setTimeout?: (callback: () => void, ms: number) => void;
  readonly now?: () => number;
}

export interface DesignWrites {
  /** Notes the state; its link and autosave are written when edits pause, from an idle callback. */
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
 * while a gesture (a drag, a slider drag) runs, nor while edits follow each other closely, and then only from
 * an idle callback, never from an input's task. A history.replaceState of a long link can take several
 * milliseconds; written right after each key press it would hold up the frame that shows the next one.
 * An unchanged design and link are not written again.
 */
export function createDesignWrites(options: DesignWritesOptions): DesignWrites {
  const { hashWriter, autosave, whenIdle, initial, quietMs = 400, maxWaitMs = 2000 } = options;
  const later = options.setTimeout ?? ((callback: () => void, ms: number) => void setTimeout(callback, ms));
  const now = options.now ?? (() => performance.now());
  let pending: AppState | null = null;
  // When the newest unwritten edit came, and the oldest.
  let lastEdit = 0;
  let firstEdit = 0;
  // A timer or an idle callback is on its way: later updates only replace `pending`.
  let waiting = false;
  // What the page opened with is what the link or the autosave already hold.
  let writtenDesign = initial.design;
  let writtenLink = linkKey(initial);

  const gestureRuns = (state: AppState): boolean => state.history.gestureStart !== null;

  function writeNow(state: AppState): void {
    pending = null;
    const link = linkKey(state);
    // Both written now, in this idle callback: their own timers would write in a task of their choosing.
    if (state.design !== writtenDesign || link !== writtenLink) {
      hashWriter.update(state.design, currentExtras(state));
      hashWriter.flush();
    }
    if (state.design !== writtenDesign) {
      autosave.save(state.design);
      autosave.flush();
    }
    writtenDesign = state.design;
    writtenLink = link;
  }

  function write(): void {
    waiting = false;
    // A gesture that began since the write was asked for asks again when it ends.
    if (pending !== null && !gestureRuns(pending)) writeNow(pending);
  }

  function wait(ms: number): void {
    waiting = true;
    later(() => {
      if (pending === null || gestureRuns(pending)) {
        waiting = false;
        return;
      }
      const left = Math.min(lastEdit + quietMs, firstEdit + maxWaitMs) - now();
      if (left > 0) wait(left);
      else whenIdle(write);
    }, ms);
  }

  return {
    update(state) {
      if (state.design === writtenDesign && linkKey(state) === writtenLink) {
        pending = null;
        return;
      }
      const at = now();
      if (pending === null) firstEdit = at;
      lastEdit = at;
      pending = state;
      if (gestureRuns(state) || waiting) return;
      wait(quietMs);
    },
    flush() {
      // On pagehide a running gesture's state is written too: nothing is lost.
      if (pending !== null) writeNow(pending);
      hashWriter.flush();
      autosave.flush();
    },
  };
}
