import type { AppState } from '../../state/types';
import type { FrameResult } from '../../worker/protocol';
import { setText } from '../draw/domWrites';
import { changeSentence, summaryOf, type Summary } from './liveSummary';

/** At most one announcement in this many milliseconds. */
export const LIVE_INTERVAL_MS = 1000;

export interface LiveDescription {
  render(state: AppState, frame: FrameResult | null): void;
}

/** Whether the frame is the design's own: computed for its scheme (a new scheme's frame may still be on its way). */
const framesDesign = (state: AppState, frame: FrameResult): boolean => JSON.stringify(frame.scheme) === JSON.stringify(state.design.scheme);

/**
 * After an edit settles (never during a drag), says politely what changed and what the curve and φ are now, at most
 * once a second: an edit within the second waits for its end, and the last of them is said.
 */
export function createLiveDescription(region: HTMLElement, now: () => number = () => performance.now()): LiveDescription {
  let spoken: Summary | null = null;
  let spokenAt = -Infinity;
  let lastFrame: FrameResult | null = null;
  let pending: Summary | null = null;
  let timer: ReturnType<typeof setTimeout> | null = null;

  const speak = (): void => {
    timer = null;
    if (pending === null || spoken === null) return;
    const sentence = changeSentence(spoken, pending);
    spoken = pending;
    pending = null;
    if (sentence === null) return;
    spokenAt = now();
    setText(region, sentence);
  };

  return {
    render(state, frame) {
      if (frame === null || frame === lastFrame || state.history.gestureStart !== null || !framesDesign(state, frame)) return;
      lastFrame = frame;
      if (spoken === null) {
        spoken = summaryOf(state.design, frame);
        return;
      }
      if (state.design === (pending ?? spoken).design) return;
      pending = summaryOf(state.design, frame);
      const wait = spokenAt + LIVE_INTERVAL_MS - now();
      if (wait <= 0) speak();
      else timer ??= setTimeout(speak, wait);
    },
  };
}
