import type { FrameResult } from '../worker/protocol';
import { say, t } from '../i18n/catalog';
import { addNotice, dismissNotice } from './notices';
import type { FramePlan } from './planFrame';
import type { Notice } from './types';

/** What the store knows of the computed frames: the newest result and what it says to the user. */
export interface FrameState {
  /** The newest frame; null before the first, and after an error that left nothing to draw. */
  readonly result: FrameResult | null;
  /** The newest request: its id and what it asked for, so that an unchanged state asks for nothing. */
  readonly request: { readonly id: number; readonly plan: FramePlan } | null;
  /** The message of the last failed computation, while no frame has been drawn since. */
  readonly error: string | null;
  /** The warning of the newest frame (e.g. interpolated ends fell back to free ends). */
  readonly warning: string | null;
  /** Why the newest request's level is lower than the design asks, if it is. */
  readonly levelNote: string | null;
}

export const initialFrame: FrameState = { result: null, request: null, error: null, warning: null, levelNote: null };

/** Actions of the frame loop and the compute worker's replies. No undo entry: they are results, not edits. */
export type FrameAction =
  | { readonly type: 'frame/requested'; readonly id: number; readonly plan: FramePlan }
  | { readonly type: 'frame/received'; readonly result: FrameResult }
  | { readonly type: 'frame/failed'; readonly error: string; readonly restarted: boolean };

const FRAME_ACTIONS: ReadonlySet<string> = new Set<FrameAction['type']>(['frame/requested', 'frame/received', 'frame/failed']);

export function isFrameAction(action: { readonly type: string }): action is FrameAction {
  return FRAME_ACTIONS.has(action.type);
}

interface Slice {
  readonly frame: FrameState;
  readonly notices: readonly Notice[];
}

/** The frame state and the notices after one frame action; pure, and the same object back when nothing changed. */
export function reduceFrame<S extends Slice>(state: S, action: FrameAction): S {
  const { frame } = state;
  switch (action.type) {
    case 'frame/requested': {
      const note = action.plan.levelNote;
      const notices = note !== null && note !== frame.levelNote ? addNotice(state.notices, 'info', t('frame.levelLowered', { note })) : state.notices;
      return { ...state, notices, frame: { ...frame, request: { id: action.id, plan: action.plan }, levelNote: note } };
    }
    case 'frame/received': {
      const { result } = action;
      let notices = state.notices;
      // The design draws again: the computation's last error no longer applies.
      const stale = frame.error === null ? undefined : notices.find((notice) => notice.kind === 'error' && notice.text === frame.error);
      if (stale) notices = dismissNotice(notices, stale.id);
      const warning = frameWarning(result) ?? null;
      if (warning !== null && warning !== frame.warning) notices = addNotice(notices, 'warning', warning);
      return { ...state, notices, frame: { ...frame, result, error: null, warning } };
    }
    case 'frame/failed': {
      // A replaced worker keeps the design and the last frame; the newest request is sent again.
      if (action.restarted) return { ...state, notices: addNotice(state.notices, 'error', action.error) };
      const notices = action.error === frame.error ? state.notices : addNotice(state.notices, 'error', action.error);
      return { ...state, notices, frame: { ...frame, result: null, error: action.error } };
    }
  }
}

/** A frame's warning in the page's language: the worker names the core's by key (it has no catalog). */
export function frameWarning(result: Pick<FrameResult, 'warning' | 'warningMessage'>): string | undefined {
  return result.warningMessage === undefined ? result.warning : say(result.warningMessage);
}
