import type { AppState, Design } from '../../state/types';
import { designAddress } from './shareEmbed';
import { setFlag } from '../draw/domWrites';
import { t } from '../../i18n/catalog';

/** In an embed, a link that opens the design in the full app, in a new tab; its address follows the design. */
export function createEmbedLink(controls: HTMLElement): { render(state: AppState): void } {
  const doc = controls.ownerDocument;
  const link = doc.createElement('a');
  link.className = 'embed-open';
  link.target = '_blank';
  link.rel = 'noopener';
  link.textContent = t('modes.openInRipplet');
  link.hidden = true;
  controls.append(link);
  let drawn: Design | null = null;
  return {
    render(state) {
      setFlag(link, 'hidden', !state.view.embed);
      if (!state.view.embed || state.design === drawn) return;
      drawn = state.design;
      link.href = designAddress(doc.location, state, { present: false, embed: false });
    },
  };
}
