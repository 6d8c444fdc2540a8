import type { AppState } from '../../state/types';
import { setAttr } from '../draw/domWrites';
import type { Layout } from '../layout';
import type { Notify } from '../toolbar/copyLink';
import type { Dispatch, View } from '../view';
import { createEmbedLink } from './embedLink';
import { createEmbedSides } from './embedSides';
import { fullscreenOf } from './fullscreen';
import { createModeButtons } from './modeButtons';
import { createPresentMode } from './presentMode';

export interface ModesView extends View {
  /** The toolbar's View group (Present, Embed) and the presentation bar: where other view buttons go. */
  readonly buttonGroups: { readonly toolbar: HTMLElement; readonly present: HTMLElement };
}

/**
 * The page's view modes, from state.view: presentation (present.css) and embed (embed.css) are attributes on the
 * app root, so that switching changes no DOM but the attribute, and the editor refits on its own resize.
 */
export function createModes(layout: Layout, options: { readonly dispatch: Dispatch; readonly getState: () => AppState }): ModesView {
  const { dispatch, getState } = options;
  const notify: Notify = (kind, text) => dispatch({ type: 'notices/notify', kind, text });
  const present = createPresentMode(layout.app, layout.stage, dispatch, getState, fullscreenOf(layout.app.ownerDocument));
  const group = createModeButtons(layout.toolbar, { getState, notify, present: (event) => present.enter(event) });
  const embedLink = createEmbedLink(layout.controls);
  const embedSides = createEmbedSides(layout.app, layout.stage.parentElement!);
  const markModes = (state: AppState): void => {
    setAttr(layout.app, 'data-present', state.view.present ? '' : null);
    setAttr(layout.app.ownerDocument.documentElement, 'data-present', state.view.present ? '' : null);
    setAttr(layout.app, 'data-embed', state.view.embed ? '' : null);
  };
  // Now, not in the first frame: that frame may stop before this view, and a page painted once in the wrong
  // mode shifts its whole layout (an embed first showed the toolbar).
  markModes(getState());
  return {
    buttonGroups: { toolbar: group, present: present.bar },
    render(state) {
      markModes(state);
      present.render(state);
      embedLink.render(state);
      embedSides.render(state);
    },
  };
}
