import { designsEqual } from './design';
import { MAX_HISTORY } from '../core/budgets';
import type { Design, History } from './types';

/** The current design together with its undo history: what every history step maps to a new pair. */
export interface Timeline {
  readonly design: Design;
  readonly history: History;
}

const remember = (past: readonly Design[], design: Design): readonly Design[] =>
  past.length < MAX_HISTORY ? [...past, design] : [...past.slice(past.length - MAX_HISTORY + 1), design];

/**
 * The timeline after a design change. Outside a gesture the old design becomes one undo step and the redo
 * list is cleared; inside a gesture nothing is recorded until gestureCommit.
 */
export function change(timeline: Timeline, design: Design): Timeline {
  const { history } = timeline;
  if (designsEqual(design, timeline.design)) return timeline;
  if (history.gestureStart !== null) return { design, history };
  return { design, history: { past: remember(history.past, timeline.design), future: [], gestureStart: null } };
}

/** Starts a gesture (a drag, a slider drag): remembers the design it began from. */
export function beginGesture(timeline: Timeline): Timeline {
  if (timeline.history.gestureStart !== null) return timeline;
  return { design: timeline.design, history: { ...timeline.history, gestureStart: timeline.design } };
}

/** Ends a gesture: its start becomes one undo step, unless the gesture changed nothing. */
export function commitGesture(timeline: Timeline): Timeline {
  const { design, history } = timeline;
  const start = history.gestureStart;
  if (start === null) return timeline;
  if (designsEqual(start, design)) return { design, history: { ...history, gestureStart: null } };
  return { design, history: { past: remember(history.past, start), future: [], gestureStart: null } };
}

/** Abandons a gesture (Escape during a drag): back to the design it began from, nothing recorded. */
export function cancelGesture(timeline: Timeline): Timeline {
  const start = timeline.history.gestureStart;
  if (start === null) return timeline;
  return { design: start, history: { ...timeline.history, gestureStart: null } };
}

/** One step back: the newest past design becomes current and the current one moves to the redo list. */
export function undo(timeline: Timeline): Timeline {
  const { design, history } = commitGesture(timeline);
  const previous = history.past[history.past.length - 1];
  if (previous === undefined) return timeline.history.gestureStart === null ? timeline : { design, history };
  return { design: previous, history: { past: history.past.slice(0, -1), future: [design, ...history.future], gestureStart: null } };
}

/** One step forward again: the reverse of undo. */
export function redo(timeline: Timeline): Timeline {
  const { design, history } = commitGesture(timeline);
  const [next, ...future] = history.future;
  if (next === undefined) return timeline.history.gestureStart === null ? timeline : { design, history };
  return { design: next, history: { past: remember(history.past, design), future, gestureStart: null } };
}
