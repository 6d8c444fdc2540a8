import { t } from '../../i18n/catalog';
import { originAllowed } from '../../state/embed/origins';
import { appMessage, embedState, readHostMessage, setActions } from '../../state/embed/protocol';
import { stateLink } from '../../state/link/link';
import type { Store } from '../../state/store';
import type { Dispatch } from '../view';
import { createChangeFeed } from './changeFeed';

export interface MessageBridgeOptions {
  readonly store: Store;
  readonly dispatch: Dispatch;
  /** The link's origin= key: the only origins heard; undefined, any. */
  readonly origins: readonly string[] | undefined;
}

/** The origin of the page that loaded this one, when it is one the link allows. */
function referrerOrigin(referrer: string, allowed: readonly string[] | undefined): string | null {
  try {
    const { origin } = new URL(referrer);
    return origin !== 'null' && originAllowed(allowed, origin) ? origin : null;
  } catch {
    return null;
  }
}

/**
 * The embed's side of the message protocol (docs/embed.md, state/embed/protocol.ts), with its parent window only:
 * a message from any other window is ignored, one from an origin the link does not allow is refused, and every
 * reply goes to the parent, addressed to its origin once known (the link's one origin, the page that loaded the
 * frame, or the first message heard), so that no other page can read the design.
 */
export function connectMessageBridge(win: Window, options: MessageBridgeOptions): void {
  const { store, dispatch, origins } = options;
  const parent = win.parent;
  if (parent === win) return;
  let known: string | null = origins?.length === 1 ? origins[0]! : referrerOrigin(win.document.referrer, origins);
  const post = (message: unknown, origin: string | null): void => {
    if (origin === null) return;
    try {
      parent.postMessage(message, origin === 'null' ? '*' : origin);
    } catch {
      // A parent gone or navigated away: there is no one to tell.
    }
  };

  win.addEventListener('message', (event) => {
    if (event.source !== parent) return;
    const read = readHostMessage(event.data);
    if (read.kind === 'other') return;
    const withId = read.id === undefined ? {} : { id: read.id };
    const request = typeof (event.data as { type?: unknown }).type === 'string' ? (event.data as { type: string }).type : '';
    if (!originAllowed(origins, event.origin)) {
      post(appMessage('error', { ...withId, request, reason: t('embedApi.foreignOrigin', { origin: event.origin, allowed: origins!.join(', ') }) }), event.origin);
      return;
    }
    known = event.origin;
    if (read.kind === 'refused') {
      post(appMessage('error', { ...withId, request, reason: read.reason }), known);
      return;
    }
    if (read.kind === 'set') {
      const set = setActions(store.getState(), read.design);
      if (!set.ok) {
        post(appMessage('error', { ...withId, request, reason: set.reason }), known);
        return;
      }
      for (const action of set.actions) dispatch(action);
    }
    post(appMessage('state', { ...withId, ...embedState(store.getState()) }), known);
  });

  createChangeFeed(store, (state) => post(appMessage('changed', embedState(state)), known), stateLink);
  // The version alone, to whoever the parent is: it tells nothing of the design.
  post(appMessage('ready'), known ?? '*');
}
