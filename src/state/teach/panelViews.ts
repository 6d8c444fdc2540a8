import type { AppState } from '../types';
import type { TeachState } from './index';

/*
 * Each editor is a panel, the left (first) one and, side by side, the right one. A panel has its own teaching
 * state (state.teach for the left, state.compare.teach for the right) and, in it, the views it shows as its
 * subject: what a figure is about, drawn first under the panel's label (the S f chart of Fig. 7, the mask and φ of
 * Figs. 4 and 5). Present's Show choice, the exports and print read the same list.
 */

/** A panel's views: the curve editor, the refinable function φ, the mask, the operator S f, the B-basis. */
export type PanelView = 'curve' | 'phi' | 'mask' | 'sf' | 'bbasis';

export const PANEL_VIEWS: readonly PanelView[] = ['curve', 'phi', 'mask', 'sf', 'bbasis'];

/** What a panel shows with no figure open: the curve editor. */
export const DEFAULT_VIEWS: readonly PanelView[] = ['curve'];

export type PanelSide = 'left' | 'right';

export function isPanelView(value: string): value is PanelView {
  return (PANEL_VIEWS as readonly string[]).includes(value);
}

/** The views in the order given, each once, unknown ones dropped; the default when none is left. */
export function panelViewsFrom(values: readonly string[]): readonly PanelView[] {
  const kept = values.filter(isPanelView).filter((view, index, all) => all.indexOf(view) === index);
  return kept.length === 0 ? DEFAULT_VIEWS : kept;
}

/** The teaching state of one panel; the right panel's is null while side by side is off. */
export function panelTeach(state: AppState, side: PanelSide): TeachState | null {
  if (side === 'left') return state.teach;
  return state.design.compare === undefined ? null : state.compare.teach;
}

/** The views a panel shows as its subject, in order; none for a right panel that is not there. */
export function panelViews(state: AppState, side: PanelSide): readonly PanelView[] {
  return panelTeach(state, side)?.lessons.views ?? [];
}
