import type { Notice } from '../../state/types';
import { t } from '../../i18n/catalog';

export type Notify = (kind: Notice['kind'], text: string) => void;

/** The page's address with the given share-link fragment in place of its current one. */
export function linkWithHash(location: Pick<Location, 'href' | 'hash'>, hash: string): string {
  const base = location.hash === '' ? location.href.replace(/#$/, '') : location.href.slice(0, -location.hash.length);
  return base + hash;
}

/** What a copier calls the text it copies: the fallback field's name and the notices. */
export interface CopyWords {
  readonly field: string;
  readonly copied: string;
  readonly selected: string;
}

const linkWords = (): CopyWords => ({
  field: t('toolbar.shareLink'),
  copied: t('toolbar.linkCopied'),
  selected: t('toolbar.linkSelected'),
});

/**
 * Copies a link (or other text) to the clipboard. Where the Clipboard API is missing or refused, the text is put in
 * a visible, selected text field (and copied from there when the browser still allows it).
 */
export function createLinkCopier(parent: HTMLElement, notify: Notify, words: CopyWords = linkWords()): (link: string) => void {
  const doc = parent.ownerDocument;
  const field = doc.createElement('input');
  field.type = 'text';
  field.readOnly = true;
  field.className = 'toolbar-link';
  field.setAttribute('aria-label', words.field);
  field.hidden = true;
  parent.append(field);

  const showField = (link: string): void => {
    field.value = link;
    field.hidden = false;
    field.focus();
    field.select();
    let copied: boolean;
    try {
      // The deprecated path is the only one left when the Clipboard API is refused.
      copied = doc.execCommand('copy');
    } catch {
      copied = false;
    }
    notify('info', copied ? words.copied : words.selected);
  };

  field.addEventListener('blur', () => {
    field.hidden = true;
  });

  return (link) => {
    const clipboard = doc.defaultView?.navigator.clipboard;
    if (clipboard === undefined || typeof clipboard.writeText !== 'function') {
      showField(link);
      return;
    }
    clipboard.writeText(link).then(
      () => notify('info', words.copied),
      () => showField(link),
    );
  };
}
