import { stateLink } from '../../state/link/link';
import type { AppState } from '../../state/types';
import { withViewOptions, type ViewOptions } from '../../state/viewOptions';
import { schemeName, schemeParamsText } from '../format/scheme';
import { linkWithHash } from '../toolbar/copyLink';
import { embedSnippet } from './embedSnippet';
import { t } from '../../i18n/catalog';

/** The address of the app showing the state's design (and its figure and sweep), with the given view keys. */
export function designAddress(location: Pick<Location, 'href' | 'hash'>, state: AppState, view: ViewOptions): string {
  return linkWithHash(location, withViewOptions(stateLink(state), view));
}

/** The <iframe> snippet that embeds the state's design: editor and sliders only, 800 × 450. */
export function embedSnippetFor(location: Pick<Location, 'href' | 'hash'>, state: AppState): string {
  const { scheme } = state.design;
  const title = t('modes.embedTitle', { scheme: schemeName(scheme), params: schemeParamsText(scheme) });
  return embedSnippet(designAddress(location, state, { present: false, embed: true }), title);
}
