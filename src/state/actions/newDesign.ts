import { defaultDesign } from '../defaults';
import { addNotice } from '../notices';
import { initialTeach } from '../teach/index';
import { keepOverlaysTrue, OVERLAYS_CAUSE } from '../teach/lifecycle';
import type { Action, AppState } from '../types';
import { t } from '../../i18n/catalog';

/**
 * Starts again from Π_c with the default scheme, in one editor. Undo policy: one step, like loading any design,
 * so that Undo goes back to the design before; the figure, pins, sweep and teaching views are view state and go.
 */
export interface NewDesignAction {
  readonly type: 'design/new';
}

/** The state after New; `reduce` is the app's reducer for one action without the lifecycle step. */
export function newDesign(state: AppState, reduce: (state: AppState, action: Action) => AppState): AppState {
  const load: Action = { type: 'design/load', design: defaultDesign };
  const loaded = keepOverlaysTrue(state, reduce(state, load), load);
  const teach = { ...initialTeach, lessons: { ...initialTeach.lessons, undoneFigure: loaded.teach.lessons.undoneFigure } };
  return { ...loaded, teach, selected: null, notices: addNotice(loaded.notices, 'info', t('change.newDefault'), OVERLAYS_CAUSE) };
}
