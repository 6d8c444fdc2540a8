import { uniqueId } from '../dom';
import { SHORTCUTS } from './shortcutList';

export interface ShortcutsDialog {
  open(): void;
  readonly element: HTMLDialogElement;
}

/** The modal "Keyboard shortcuts" dialog, built from SHORTCUTS. Escape or Close shuts it. */
export function createShortcutsDialog(parent: HTMLElement): ShortcutsDialog {
  const doc = parent.ownerDocument;
  const make = <K extends keyof HTMLElementTagNameMap>(tag: K, into: HTMLElement, className?: string, text?: string): HTMLElementTagNameMap[K] => {
    const node = doc.createElement(tag);
    if (className !== undefined) node.className = className;
    if (text !== undefined) node.textContent = text;
    into.append(node);
    return node;
  };
  const dialog = make('dialog', parent, 'shortcuts-dialog');
  const heading = make('h2', dialog, 'shortcuts-heading', 'Keyboard shortcuts');
  heading.id = uniqueId('shortcuts');
  dialog.setAttribute('aria-labelledby', heading.id);
  const body = make('div', dialog, 'shortcuts-body');
  for (const group of SHORTCUTS) {
    const section = make('section', body, 'shortcuts-group');
    make('h3', section, undefined, group.title);
    const list = make('dl', section);
    for (const shortcut of group.shortcuts) {
      const row = make('div', list, 'shortcut');
      const keys = make('dt', row);
      shortcut.keys.forEach((combination, i) => {
        if (i > 0) keys.append(doc.createTextNode(' or '));
        // A combination never breaks across lines; the list of them may.
        const group = make('span', keys, 'shortcut-keys');
        combination.forEach((key, j) => {
          if (j > 0) group.append(doc.createTextNode('+'));
          make('kbd', group, undefined, key);
        });
      });
      make('dd', row, undefined, shortcut.action);
    }
  }
  const close = make('button', make('div', dialog, 'shortcuts-actions'), undefined, 'Close');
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
