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

/** The notice in English (the catalog's change.newDefault says it in the page's language). */
export const NEW_DESIGN_NOTICE = 'New design: the polygon Π_c with Pitolli h = 0.5, N = 2, M = 3 (Undo goes back).';

/** The state after New; `reduce` is the app's reducer for one action without the lifecycle step. */
export function newDesign(state: AppState, reduce: (state: AppState, action: Action) => AppState): AppState {
  const load: Action = { type: 'design/load', design: defaultDesign };
  const loaded = keepOverlaysTrue(state, reduce(state, load), load);
  const teach = { ...initialTeach, lessons: { ...initialTeach.lessons, undoneFigure: loaded.teach.lessons.undoneFigure } };
  return { ...loaded, teach, selected: null, notices: addNotice(loaded.notices, 'info', t('change.newDefault'), OVERLAYS_CAUSE) };
}
