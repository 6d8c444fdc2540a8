import { createHashWriter } from '../../state/hashWriter';
import { clause } from '../../state/messages';
import { currentExtras, parseLink, stateLink, type LinkExtras } from '../../state/hash';
import { linkOpening } from '../../state/link/open';
import type { Store } from '../../state/store';
import type { AppState, Design } from '../../state/types';
import type { Dispatch } from '../view';

export interface LinkSync {
  /** Writes a waiting address-bar link now (on pagehide). */
  flush(): void;
}

/**
 * The one path for links, both ways. Out: the address bar follows the design and the view-only keys
 * (replaceState, throttled, no history entries). In: a link opened at start, pasted into the address bar or
 * followed from history is read by the same parser, and its design and extras are opened together, as one
 * batch that the address bar sees only when it is complete; a link that cannot be read changes nothing and
 * says why, and the address bar goes back to what the app shows. This is the only hashchange listener.
 */
export function connectLinkSync(page: Window, store: Store, dispatch: Dispatch, startExtras: LinkExtras | null): LinkSync {
  const writer = createHashWriter((hash) => page.history.replaceState(page.history.state, '', hash));
  let lastDesign: Design | null = null;
  let lastExtras = '';
  let holding = false;

  const sync = (state: AppState): void => {
    const extras = currentExtras(state);
    const key = JSON.stringify(extras);
    if (state.design === lastDesign && key === lastExtras) return;
    lastDesign = state.design;
    lastExtras = key;
    writer.update(state.design, extras);
  };
  const batch = (actions: readonly Parameters<Dispatch>[0][]): void => {
    holding = true;
    try {
      for (const action of actions) dispatch(action);
    } finally {
      holding = false;
    }
    sync(store.getState());
  };
  const warn = (warnings: readonly string[]): void => {
    for (const text of warnings) dispatch({ type: 'notify', kind: 'warning', text });
  };

  store.subscribe((state) => {
    if (!holding) sync(state);
  });
  // The address bar holds what the app opened with (or nothing): it is written once something differs from it.
  lastDesign = store.getState().design;
  lastExtras = JSON.stringify(currentExtras(store.getState()));
  if (startExtras !== null) {
    const opening = linkOpening({ ok: true, design: store.getState().design, extras: startExtras }, store.getState(), { loadDesign: false });
    batch(opening.actions);
    warn(opening.warnings);
  }

  page.addEventListener('hashchange', (event) => {
    // The URL navigated to, not location.hash: a throttled write may already have replaced the address.
    const link = parseLink(new URL(event.newURL).hash);
    if (!link.ok) {
      dispatch({ type: 'notify', kind: 'error', text: `The link was not opened: ${clause(link.error)}. The design stays as it was.` });
      writer.flush();
      page.history.replaceState(page.history.state, '', stateLink(store.getState()));
      return;
    }
    const opening = linkOpening(link, store.getState(), { loadDesign: true });
    batch(opening.actions);
    warn(opening.warnings);
    // The address bar now holds the complete link of what is shown (fig=pitolli-1 alone becomes the whole design).
    writer.flush();
  });

  return { flush: () => writer.flush() };
}
