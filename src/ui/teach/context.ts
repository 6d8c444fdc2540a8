import type { AppState } from '../../state/types';
import type { JobClient } from '../../worker/jobClient';
import type { EditorView } from '../editor/editor';
import type { Dispatch } from '../view';

/** What a teaching panel may use: actions, the teaching worker, the editor's overlay layers, and the state. */
export interface TeachContext {
  readonly dispatch: Dispatch;
  readonly jobs: JobClient;
  readonly editor: EditorView;
  readonly getState: () => AppState;
  /** Where the open figure's caption and legend go, next to the drawing (the layout's stage); else the gallery. */
  readonly figureSlot?: HTMLElement;
}
