import type { Action, AppState } from '../types';
import { EXTRA_NAMES, extraKey } from './extras';
import type { LinkResult } from './link';

type ReadLink = Extract<LinkResult, { ok: true }>;

/** What opening a link does to the running app: the actions, in order, and what to tell the user. */
export interface LinkOpening {
  readonly actions: readonly Action[];
  readonly warnings: readonly string[];
}

/**
 * Opening a read link: its design as one undoable loadDesign (left out at start, where the store begins with
 * it), then each view-only key's actions in the order extras.ts declares them, absent keys taking away what
 * the state shows. The same for a link opened at start, pasted into the address bar or followed from history.
 */
export function linkOpening(link: ReadLink, state: AppState, { loadDesign }: { readonly loadDesign: boolean }): LinkOpening {
  const actions: Action[] = loadDesign ? [{ type: 'design/load', design: link.design }] : [];
  // What of the link's design was not applied (a malformed compare key) is said first.
  const warnings: string[] = loadDesign && link.warning !== undefined ? [link.warning] : [];
  // Each key opens into the link's design: a sweep is checked against the scheme it will be drawn with.
  const into: AppState = { ...state, design: link.design };
  for (const name of EXTRA_NAMES) {
    const opened = extraKey(name).open(link.extras[name], into);
    actions.push(...opened.actions);
    if (opened.warning !== undefined) warnings.push(opened.warning);
  }
  return { actions, warnings };
}
