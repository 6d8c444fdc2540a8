import { appendElement, uniqueId } from '../dom';
import { KEY_WORDS, SHORTCUTS } from './shortcutList';
import { t } from '../../i18n/catalog';
// The English of this chunk's views arrives with them.
import '../../i18n/late';

export interface ShortcutsDialog {
  open(): void;
  readonly element: HTMLDialogElement;
}

/** The modal "Keyboard shortcuts" dialog, built from SHORTCUTS. Escape or Close shuts it. */
export function createShortcutsDialog(parent: HTMLElement): ShortcutsDialog {
  const doc = parent.ownerDocument;
  const dialog = appendElement('dialog', parent, 'shortcuts-dialog');
  const heading = appendElement('h2', dialog, 'shortcuts-heading', t('shortcuts.heading'));
  heading.id = uniqueId('shortcuts');
  dialog.setAttribute('aria-labelledby', heading.id);
  const body = appendElement('div', dialog, 'shortcuts-body');
  // The list scrolls in a short window: a keyboard stop lets it be scrolled without a mouse.
  body.tabIndex = 0;
  body.setAttribute('role', 'region');
  body.setAttribute('aria-label', t('shortcuts.region'));
  for (const group of SHORTCUTS) {
    const section = appendElement('section', body, 'shortcuts-group');
    appendElement('h3', section, undefined, t(group.title));
    const list = appendElement('dl', section);
    for (const shortcut of group.shortcuts) {
      const row = appendElement('div', list, 'shortcut');
      const keys = appendElement('dt', row);
      shortcut.keys.forEach((combination, i) => {
        if (i > 0) keys.append(doc.createTextNode(t('shortcuts.or')));
        // A combination never breaks across lines; the list of them may.
        const group = appendElement('span', keys, 'shortcut-keys');
        combination.forEach((key, j) => {
          if (j > 0) group.append(doc.createTextNode('+'));
          const word = KEY_WORDS[key];
          appendElement('kbd', group, undefined, word === undefined ? key : t(word));
        });
      });
      appendElement('dd', row, undefined, t(shortcut.action));
    }
  }
  const close = appendElement('button', appendElement('div', dialog, 'shortcuts-actions'), undefined, t('dialog.close'));
  close.type = 'button';
  close.addEventListener('click', () => dialog.close());
  // A click on the backdrop (outside the dialog's box) closes it too.
  dialog.addEventListener('click', (event) => {
    if (event.target === dialog) {
      const box = dialog.getBoundingClientRect();
      const inside = event.clientX >= box.left && event.clientX <= box.right && event.clientY >= box.top && event.clientY <= box.bottom;
      if (!inside) dialog.close();
    }
  });
  return {
    element: dialog,
    open() {
      if (!dialog.open) dialog.showModal();
      close.focus();
    },
  };
}
