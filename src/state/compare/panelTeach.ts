import { figureById } from '../figures';
import { figureTeachActions } from '../figures/actions';
import { initialTeach, reduceTeach, type TeachState } from '../teach/index';
import type { AppState } from '../types';
import { figureSides } from './figures';

/*
 * The right panel's teaching state follows the left one's figure: a left/right figure shown side by side (its part
 * 0, with the right part's scheme as the compare scheme) gives the right editor the right part's own overlays,
 * iterations, Function mode and views, exactly those the right part shows when it is opened alone. When the figure
 * goes, or side by side does, the right panel starts empty again.
 */

/** The right panel's teaching state for a figure's right part, kept from `teach` where it still holds. */
function rightPartTeach(teach: TeachState, figure: string): TeachState {
  const found = figureById(figure);
  if (found === null) return teach;
  let next = teach;
  for (const step of figureTeachActions(found, 1)) next = reduceTeach(next, step);
  return next;
}

/** Which figure the right panel should show now, or null for none. */
function rightFigure(state: AppState): string | null {
  const { figure, part } = state.teach.lessons;
  if (figure === null || part !== 0 || state.design.compare === undefined) return null;
  const found = figureById(figure);
  return found !== null && figureSides(found) !== null ? figure : null;
}

/** The state with the right panel's teaching state true to the left panel's figure and to side by side. */
export function keepRightPanelTrue(state: AppState): AppState {
  const right = state.compare.teach;
  const figure = rightFigure(state);
  let teach = right;
  if (state.design.compare === undefined) teach = initialTeach;
  else if (figure !== null && (right.lessons.figure !== figure || right.lessons.part !== 1)) teach = rightPartTeach(right, figure);
  else if (figure === null && right.lessons.figure !== null) teach = initialTeach;
  return teach === right ? state : { ...state, compare: { ...state.compare, teach } };
}
