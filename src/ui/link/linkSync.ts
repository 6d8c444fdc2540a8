import { clause } from '../../state/messages';
import { parseLink, stateLink, type LinkExtras } from '../../state/hash';
import { linkOpening } from '../../state/link/open';
import type { Store } from '../../state/store';
import type { Dispatch } from '../view';

/**
 * The one way in for links. A link opened at start (its view keys: the store began with its design), pasted
 * into the address bar or followed from history is read by the same parser, and its design and extras are
 * opened together, in the order linkOpening gives; the address bar is then written by the design writes, with
 * the whole link of what is shown. A link that cannot be read changes nothing and says why, and the address bar
 * goes back to what the app shows. This is the only hashchange listener.
 */
export function connectLinkSync(page: Window, store: Store, dispatch: Dispatch, startExtras: LinkExtras | null): void {
  const open = (opening: ReturnType<typeof linkOpening>): void => {
    for (const action of opening.actions) dispatch(action);
    for (const text of opening.warnings) dispatch({ type: 'notify', kind: 'warning', text });
  };
  if (startExtras !== null) open(linkOpening({ ok: true, design: store.getState().design, extras: startExtras }, store.getState(), { loadDesign: false }));

  page.addEventListener('hashchange', (event) => {
    // The URL navigated to, not location.hash: a waiting write may already have replaced the address.
    const link = parseLink(new URL(event.newURL).hash);
    if (link.ok) {
      open(linkOpening(link, store.getState(), { loadDesign: true }));
      return;
    }
    dispatch({ type: 'notify', kind: 'error', text: `The link was not opened: ${clause(link.error)}. The design stays as it was.` });
    page.history.replaceState(page.history.state, '', stateLink(store.getState()));
  });
}
