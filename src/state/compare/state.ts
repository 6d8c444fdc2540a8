import { frameWarning, initialFrame, reduceFrame, type FrameAction, type FrameState } from '../frame';
import { initialTeach, reduceTeach, type TeachAction, type TeachState } from '../teach/index';
import type { Notice } from '../types';
import { t } from '../../i18n/catalog';

/**
 * What the store knows of the second editor: its frames (the same record the first editor's frames keep) and its
 * own teaching state (overlays, pins, iterations, Function mode, shape tools, the views it shows), so that the
 * right panel of a figure is as complete as its left one.
 */
export interface CompareState {
  readonly frame: FrameState;
  readonly teach: TeachState;
}

export const initialCompare: CompareState = { frame: initialFrame, teach: initialTeach };

/**
 * The second editor's frame actions: the first editor's, prefixed. Its frames are requested and answered apart
 * (its own compute client), so that neither editor's worker ever waits for the other's.
 */
export type CompareAction =
  | { readonly type: 'compare/frameRequested' } & Omit<Extract<FrameAction, { type: 'frame/requested' }>, 'type'>
  | { readonly type: 'compare/frameReceived' } & Omit<Extract<FrameAction, { type: 'frame/received' }>, 'type'>
  | { readonly type: 'compare/frameFailed' } & Omit<Extract<FrameAction, { type: 'frame/failed' }>, 'type'>
  /** A teaching action of the second editor (its overlays computed, its iterations stepped, …). */
  | { readonly type: 'compare/teach'; readonly action: TeachAction };

export function isCompareAction(action: { readonly type: string }): action is CompareAction {
  return action.type.startsWith('compare/');
}

/** What the second editor's messages start with, so that a notice says which editor it is about. */
/** A message about the second editor, marked as its own. */
export const rightEditor = (message: string): string => t('frame.rightEditor', { message });

/** The first editor's frame action that reduces the same way, its messages marked as the second editor's. */
function asFrameAction(action: Exclude<CompareAction, { type: 'compare/teach' }>): FrameAction {
  switch (action.type) {
    case 'compare/frameRequested': {
      const { levelNote } = action.plan;
      return { type: 'frame/requested', id: action.id, plan: levelNote === null ? action.plan : { ...action.plan, levelNote: rightEditor(levelNote) } };
    }
    case 'compare/frameReceived': {
      const warning = frameWarning(action.result);
      if (warning === undefined) return { type: 'frame/received', result: action.result };
      const { warningMessage: _said, ...result } = action.result;
      return { type: 'frame/received', result: { ...result, warning: rightEditor(warning) } };
    }
    case 'compare/frameFailed':
      return { type: 'frame/failed', error: rightEditor(action.error), restarted: action.restarted };
  }
}

interface Slice {
  readonly compare: CompareState;
  readonly notices: readonly Notice[];
}

/** The second editor's frame state and the notices after one of its frame actions; the same object when nothing changed. */
export function reduceCompare<S extends Slice>(state: S, action: CompareAction): S {
  if (action.type === 'compare/teach') {
    const teach = reduceTeach(state.compare.teach, action.action);
    return teach === state.compare.teach ? state : { ...state, compare: { ...state.compare, teach } };
  }
  const before = { frame: state.compare.frame, notices: state.notices };
  const after = reduceFrame(before, asFrameAction(action));
  if (after === before) return state;
  return { ...state, compare: { ...state.compare, frame: after.frame }, notices: after.notices };
}
