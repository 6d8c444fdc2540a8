import type { Notice } from '../../state/types';

export type Notify = (kind: Notice['kind'], text: string) => void;

/** The page's address with the given share-link fragment in place of its current one. */
export function linkWithHash(location: Pick<Location, 'href' | 'hash'>, hash: string): string {
  const base = location.hash === '' ? location.href.replace(/#$/, '') : location.href.slice(0, -location.hash.length);
  return base + hash;
}

/**
 * Copies a link to the clipboard. Where the Clipboard API is missing or refused, the link is put in a
 * visible, selected text field (and copied from there when the browser still allows it).
 */
export function createLinkCopier(parent: HTMLElement, notify: Notify): (link: string) => void {
  const doc = parent.ownerDocument;
  const field = doc.createElement('input');
  field.type = 'text';
  field.readOnly = true;
  field.className = 'toolbar-link';
  field.setAttribute('aria-label', 'Share link');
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
    notify('info', copied ? 'Link copied' : 'The link is selected in the field beside the toolbar: press Ctrl+C (⌘C) to copy it');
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
      () => notify('info', 'Link copied'),
      () => showField(link),
    );
  };
}
