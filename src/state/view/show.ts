import { figureById } from '../figures';
import type { AppState } from '../types';

/** What presentation mode can project: the curve editor, the mask, φ and S f (function mode's chart). */
export type ShowView = 'curve' | 'mask' | 'phi' | 'sf';

/** Every view, in the order they stand on the screen (the papers' order: the mask left of φ). */
export const SHOW_VIEWS: readonly ShowView[] = ['curve', 'mask', 'phi', 'sf'];

/**
 * What a figure is about, when that is not its curve: Figs. 4 and 5 draw masks and φ, Fig. 7 two operators S f,
 * Fig. 1 the curves γ_N (left) beside S_N f (right).
 */
const FIGURE_SUBJECTS: Readonly<Record<string, readonly ShowView[]>> = {
  'pitolli-1': ['curve', 'sf'],
  'pitolli-4': ['mask', 'phi'],
  'pitolli-5': ['mask', 'phi'],
  'pitolli-7': ['sf'],
};

/** The views the open figure is about; the curve alone when no figure is open or it is about its curve. */
export function figureSubject(figure: string | null): readonly ShowView[] {
  return (figure !== null && figureById(figure) !== null ? FIGURE_SUBJECTS[figure] : undefined) ?? ['curve'];
}

/** The views presentation mode projects now: the lecturer's choice, else what the open figure is about. */
export function shownViews(state: AppState): readonly ShowView[] {
  return state.view.show ?? figureSubject(state.teach.lessons.figure);
}

/** The views in screen order, each once; null when none of them is a view. */
export function normalShow(views: readonly string[]): ShowView[] | null {
  const picked = SHOW_VIEWS.filter((view) => views.includes(view));
  return picked.length === 0 ? null : picked;
}

export const sameShow = (a: readonly ShowView[] | null, b: readonly ShowView[] | null): boolean =>
  a === b || (a !== null && b !== null && a.length === b.length && a.every((view, i) => view === b[i]));
