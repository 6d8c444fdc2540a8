import { figureById } from '../figures';
import { addNotice } from '../notices';
import { reduceTeach } from '../teach/index';
import { keepOverlaysTrue } from '../teach/lifecycle';
import type { Action, AppState } from '../types';
import { figureTeachActions } from './actions';
import { t } from '../../i18n/catalog';

type OpenFigure = Extract<Action, { type: 'figures/open' }>;

/**
 * Opening a figure: its design is loaded as one undoable step (what belonged to the previous design goes, with one
 * notice), then its caption, overlays, iterations and analysis settings are shown. `reduce` is the app's reducer
 * without this lifecycle step.
 */
export function openFigure(state: AppState, action: OpenFigure, reduce: (state: AppState, action: Action) => AppState): AppState {
  const figure = figureById(action.figure);
  const index = Math.max(0, Math.floor(action.part ?? 0));
  const part = figure?.parts[index];
  if (figure === null || part === undefined) {
    const text = action.part ? t('refuse.figure.nonePart', { figure: action.figure, part: String(index) }) : t('refuse.figure.none', { figure: action.figure });
    return { ...state, notices: addNotice(state.notices, 'error', text) };
  }
  const loaded = keepOverlaysTrue(state, reduce(state, { type: 'design/load', design: part.design }), action);
  let { teach } = loaded;
  for (const step of figureTeachActions(figure, index)) teach = reduceTeach(teach, step);
  const opened = keepOverlaysTrue(loaded, { ...loaded, teach }, action);
  // Another part of the figure already open: its parts are one history, which Undo and Redo walk through.
  const before = state.teach.lessons;
  if (before.figure !== figure.id || opened.teach.lessons.figure !== figure.id) return opened;
  const lessons = opened.teach.lessons;
  const figureParts = [...before.figureParts.filter((shown) => shown.part !== lessons.part), ...lessons.figureParts];
  return { ...opened, teach: { ...opened.teach, lessons: { ...lessons, figureParts } } };
}
