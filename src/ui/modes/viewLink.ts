import type { ViewOptions } from '../../state/viewOptions';
import { withViewOptions } from '../../state/viewOptions';

/** Keeps the view keys (present=1, embed=1) in the address bar, beside the design's link that the hash writer keeps. */
export interface ViewLink {
  /** The design's link with the current view keys added: what the hash writer should write. */
  withView(hash: string): string;
  /** Writes the view keys into the address when they changed; says whether they did. */
  update(view: ViewOptions): boolean;
}

export function createViewLink(win: Window, initial: ViewOptions): ViewLink {
  let written = initial;
  return {
    withView: (hash) => withViewOptions(hash, written),
    update(view) {
      if (view.present === written.present && view.embed === written.embed) return false;
      written = view;
      const hash = withViewOptions(win.location.hash, view);
      win.history.replaceState(win.history.state, '', hash === '' ? win.location.pathname + win.location.search : hash);
      return true;
    },
  };
}
