import type { AppState, Design } from '../../state/types';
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
  // The summaries walk the whole curve: they are made when the sentence is due, in a task of their own, never in
  // the frame that draws the edit.
  let spoken: Summary | null = null;
  let first: { readonly design: Design; readonly frame: FrameResult } | null = null;
  let latest: { readonly design: Design; readonly frame: FrameResult } | null = null;
  let spokenAt = -Infinity;
  let lastFrame: FrameResult | null = null;
  let timer: ReturnType<typeof setTimeout> | null = null;

  const speak = (): void => {
    timer = null;
    if (latest === null) return;
    if (first !== null) {
      spoken = summaryOf(first.design, first.frame);
      first = null;
    }
    const next = summaryOf(latest.design, latest.frame);
    latest = null;
    const sentence = spoken === null ? null : changeSentence(spoken, next);
    spoken = next;
    if (sentence === null) return;
    spokenAt = now();
    setText(region, sentence);
  };

  return {
    render(state, frame) {
      if (frame === null || frame === lastFrame || state.history.gestureStart !== null || !framesDesign(state, frame)) return;
      lastFrame = frame;
      if (spoken === null && first === null) {
        first = { design: state.design, frame };
        return;
      }
      if (state.design === (latest ?? first ?? spoken)!.design) return;
      latest = { design: state.design, frame };
      timer ??= setTimeout(speak, Math.max(0, spokenAt + LIVE_INTERVAL_MS - now()));
    },
  };
}
