import { clause } from '../../state/messages';
import { parseLink, stateLink } from '../../state/link/link';
import { type LinkExtras } from '../../state/link/extras';
import { keepReplacedDesign } from '../../state/link/keepReplaced';
import { linkOpening } from '../../state/link/open';
import type { KeyValueStorage } from '../../state/storage';
import type { Store } from '../../state/store';
import { splitViewOptions, withViewOptions } from '../../state/viewOptions';
import type { Dispatch } from '../view';
import { t } from '../../i18n/catalog';

/**
 * The one way in for links. A link opened at start (its view keys: the store began with its design), pasted
 * into the address bar or followed from history is read by the same parser, and its design and extras are
 * opened together, in the order linkOpening gives; the address bar is then written by the design writes, with
 * the whole link of what is shown. A link that cannot be read changes nothing and says why, and the address bar
 * goes back to what the app shows. A link that replaces an unsaved design keeps it in Saved designs first
 * (state/link/keepReplaced.ts), as a link opened at start does. The view keys present and embed are split off before the link is read
 * (state/viewOptions.ts) and set the page's view. This is the only hashchange listener.
 */
/** The cause of the notice that a pasted link was not opened: the next link that opens takes it away. */
const LINK_CAUSE = 'link';

type ParsedLink = Extract<ReturnType<typeof parseLink>, { ok: true }>;

/** A link whose lesson must be unpacked before it opens (ui/course/deferredLesson.ts): it opens whole, or not at all. */
export interface LinkDeferral {
  /**
   * Opens the link, or says why not, when it carries a lesson still to be unpacked; false: open it at once. `open`
   * opens the link, or the part of it given (its design without a refused lesson).
   */
  defer(link: ParsedLink, open: (part?: ParsedLink) => void, refuse: () => void): boolean;
  /** A start link held back for its lesson (its design was not opened at start): opened like a pasted one. */
  readonly startLink?: string;
}

export function connectLinkSync(page: Window, store: Store, dispatch: Dispatch, startExtras: LinkExtras | null, storage: KeyValueStorage | null, deferral?: LinkDeferral): void {
  const open = (opening: ReturnType<typeof linkOpening>): void => {
    for (const action of opening.actions) dispatch(action);
    for (const text of opening.warnings) dispatch({ type: 'notices/notify', kind: 'warning', text });
  };
  if (startExtras !== null) open(linkOpening({ ok: true, design: store.getState().design, extras: startExtras }, store.getState(), { loadDesign: false }));

  page.addEventListener('hashchange', (event) => {
    // The URL navigated to, not location.hash: a waiting write may already have replaced the address.
    // The page's view keys (present, embed) are split off first; the rest is the design's link, if any.
    const changed = splitViewOptions(new URL(event.newURL).hash);
    dispatch({ type: 'view/set', view: changed.lang === undefined ? changed.view : { ...changed.view, lang: changed.lang } });
    if (changed.rest === '') return;
    openRest(changed.rest);
  });
  const putBack = (): void => page.history.replaceState(page.history.state, '', withViewOptions(stateLink(store.getState()), store.getState().view));

  function openRest(rest: string): void {
    const link = parseLink(rest);
    if (link.ok) {
      const openNow = (part: ParsedLink = link): void => {
        const kept = keepReplacedDesign(storage, store.getState().design, part.design);
        dispatch({ type: 'notices/resolve', cause: LINK_CAUSE });
        open(linkOpening(part, store.getState(), { loadDesign: true }));
        if (kept !== null) dispatch({ type: 'notices/notify', kind: kept.kind, text: kept.text, cause: 'link-replaced' });
      };
      if (deferral?.defer(link, openNow, putBack) !== true) openNow();
      return;
    }
    dispatch({ type: 'notices/notify', kind: 'error', text: t('notices.linkNotOpened', { error: clause(link.error) }), cause: LINK_CAUSE });
    putBack();
  }
  if (deferral?.startLink !== undefined) openRest(deferral.startLink);
}
