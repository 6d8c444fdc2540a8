import type { Notify } from '../toolbar/copyLink';
import { createLinkCopier } from '../toolbar/copyLink';
import type { AppState } from '../../state/types';
import { textButton } from '../dom';
import { t } from '../../i18n/catalog';
import { elementSnippetFor } from './elementSnippet';
import { embedSnippetFor } from './shareEmbed';

const embedWords = () => ({
  field: t('modes.embedCode'),
  copied: t('modes.embedCopied'),
  selected: t('modes.embedSelected'),
});

/**
 * The toolbar's view group: Present (presentation mode), Embed (copies an <iframe> of the current design) and
 * Element (copies the <script> and <ripplet-editor> of it); returns the group.
 */
export function createModeButtons(toolbar: HTMLElement, options: {
  readonly getState: () => AppState;
  readonly notify: Notify;
  readonly present: (event: Event) => void;
}): HTMLElement {
  const doc = toolbar.ownerDocument;
  const group = doc.createElement('div');
  group.className = 'toolbar-group';
  group.setAttribute('role', 'group');
  group.setAttribute('aria-label', t('modes.group.view'));
  // Under the toolbar's More on a phone; beside Undo and Redo from a tablet's width up (toolbar.css).
  group.dataset.fold = 'phone';
  toolbar.append(group);
  const present = textButton(group, t('modes.present'), 'present-button', (event) => options.present(event));
  present.title = t('modes.present.title');
  const copy = createLinkCopier(group, options.notify, embedWords());
  const embed = textButton(group, t('modes.embed'), 'embed-button', () => copy(embedSnippetFor(doc.location, options.getState())));
  embed.title = t('modes.embed.title');
  const copyElement = createLinkCopier(group, options.notify, { field: t('embed.elementField'), copied: t('embed.elementCopied'), selected: t('embed.elementSelected') });
  const element = textButton(group, t('embed.elementButton'), 'element-button', () => copyElement(elementSnippetFor(doc.location, options.getState())));
  element.title = t('embed.elementButtonTitle');
  return group;
}
