import { deleteDesign, DESIGNS_KEY, listDesigns, listSaved, openDesign, RECOVERY_PREFIX, renameDesign, saveDesign, type KeyValueStorage } from '../../state/persist';
import { sentence } from '../../state/messages';
import type { Design } from '../../state/types';
import { uniqueId } from '../dom';
import { designThumbnail } from './designThumbnail';
import type { Notify } from './copyLink';
import { createDamagedList } from './damagedList';
import { t } from '../../i18n/catalog';

export interface SavedDesignsOptions {
  readonly storage: KeyValueStorage | null;
  readonly notify: Notify;
  readonly current: () => Design;
  readonly load: (design: Design, name: string) => void;
}

/** The Saved designs dialog's handle: open it from the toolbar button. */
export interface SavedDesignsDialog {
  open(): void;
}

/** One saved design as the list shows it. */
export interface SavedEntry {
  readonly name: string;
  readonly design: Design;
}

type Make = <K extends keyof HTMLElementTagNameMap>(tag: K, parent: HTMLElement, className?: string, text?: string) => HTMLElementTagNameMap[K];

/**
 * A dialog to save the current design under a name, and to open, rename or delete saved ones. Saving over an
 * existing name asks for a second Save first; every storage fault is shown as a warning, never thrown. A damaged
 * entry does not hide the others: it is set aside and listed under Damaged, with Delete.
 */
export function createSavedDesigns(parent: HTMLElement, options: SavedDesignsOptions): SavedDesignsDialog {
  const doc = parent.ownerDocument;
  const make: Make = (tag, into, className, text) => {
    const node = doc.createElement(tag);
    if (className !== undefined) node.className = className;
    if (text !== undefined) node.textContent = text;
    into.append(node);
    return node;
  };
  const button = (into: HTMLElement, text: string, label?: string): HTMLButtonElement => {
    const node = make('button', into, undefined, text);
    node.type = 'button';
    if (label !== undefined) node.setAttribute('aria-label', label);
    return node;
  };

  const dialog = make('dialog', parent, 'saved-designs');
  const headingId = uniqueId('saved-designs');
  dialog.setAttribute('aria-labelledby', headingId);
  const heading = make('h2', dialog, 'saved-heading', t('files.saved.heading'));
  heading.id = headingId;

  const form = make('form', dialog, 'saved-save');
  const nameLabel = make('label', form, undefined, t('files.saved.name'));
  const nameInput = make('input', form);
  nameInput.type = 'text';
  nameInput.id = uniqueId('saved-name');
  nameInput.maxLength = 80;
  nameInput.autocomplete = 'off';
  nameLabel.htmlFor = nameInput.id;
  const saveButton = make('button', form, undefined, t('files.saved.save'));
  saveButton.type = 'submit';

  const status = make('p', dialog, 'saved-status');
  status.setAttribute('role', 'status');
  const list = make('ul', dialog, 'saved-list');
  const damaged = createDamagedList(dialog, options.storage, (text) => fault(text), (entry) => say(t('files.damaged.deleted', { what: entry.what })));
  const closeButton = button(make('div', dialog, 'saved-actions'), t('dialog.close'));

  let replacing: string | null = null;
  let renaming: string | null = null;

  const say = (text: string): void => {
    status.textContent = text;
  };
  const fault = (text: string): void => {
    say(text);
    options.notify('warning', text);
  };

  function renameRow(item: HTMLLIElement, name: string): void {
    const rename = make('form', item, 'saved-rename');
    const input = make('input', rename);
    input.type = 'text';
    input.maxLength = 80;
    input.value = name;
    input.setAttribute('aria-label', t('files.saved.newName', { name }));
    const confirm = make('button', rename, undefined, t('files.saved.rename'));
    confirm.type = 'submit';
    const cancel = button(rename, t('files.saved.cancel'));
    rename.addEventListener('submit', (event) => {
      event.preventDefault();
      const done = renameDesign(options.storage, name, input.value);
      if (!done.ok) {
        fault(done.error);
        return;
      }
      renaming = null;
      say(t('files.saved.renamed', { name, to: input.value.trim() }));
      refresh();
    });
    cancel.addEventListener('click', () => {
      renaming = null;
      refresh();
    });
    queueMicrotask(() => input.select());
  }

  /** One saved design's row: its thumbnail and name, then Open, Rename and Delete. */
  function renderEntry(item: HTMLLIElement, { name, design }: SavedEntry): void {
    item.append(designThumbnail(doc, design, name));
    make('span', item, 'saved-name', name);
    button(item, t('files.saved.open'), t('files.saved.openNamed', { name })).addEventListener('click', () => {
      const opened = openDesign(options.storage, name);
      if (!opened.ok) {
        fault(opened.error);
        refresh();
        return;
      }
      dialog.close();
      options.load(opened.design, name);
    });
    button(item, t('files.saved.rename'), t('files.saved.renameNamed', { name })).addEventListener('click', () => {
      renaming = name;
      refresh();
    });
    button(item, t('files.saved.delete'), t('files.saved.deleteNamed', { name })).addEventListener('click', () => {
      const done = deleteDesign(options.storage, name);
      if (!done.ok) {
        fault(done.error);
        return;
      }
      say(t('files.saved.deletedNamed', { name }));
      refresh();
    });
  }

  function refresh(): void {
    list.replaceChildren();
    const listed = listSaved(options.storage);
    damaged.refresh();
    if (!listed.ok) {
      fault(listed.error);
      return;
    }
    // A damaged entry found now has just been set aside: say so once, beside the list.
    if (listed.setAside.length > 0) fault(sentence(listed.setAside.join('; ')));
    if (listed.entries.length === 0) make('li', list, 'saved-empty', t('files.saved.empty'));
    for (const entry of listed.entries) {
      const item = make('li', list, 'saved-item');
      if (renaming === entry.name) renameRow(item, entry.name);
      else renderEntry(item, entry);
    }
  }

  form.addEventListener('submit', (event) => {
    // Handled here: the page's policy forbids form submissions, and none is wanted.
    event.preventDefault();
    const name = nameInput.value.trim();
    const listed = listDesigns(options.storage);
    if (listed.ok && listed.names.includes(name) && replacing !== name) {
      replacing = name;
      say(t('files.saved.replace', { name }));
      return;
    }
    replacing = null;
    const saved = saveDesign(options.storage, nameInput.value, options.current());
    if (!saved.ok) {
      fault(saved.error);
      return;
    }
    say(t('files.saved.savedNamed', { name }));
    options.notify('info', t('files.saved.savedAs', { name }));
    nameInput.value = '';
    refresh();
  });
  nameInput.addEventListener('input', () => {
    replacing = null;
  });
  closeButton.addEventListener('click', () => dialog.close());
  // Another tab saved, renamed or deleted a design, or set one aside: the open list follows.
  doc.defaultView?.addEventListener('storage', (event) => {
    if (dialog.open && renaming === null && (event.key === DESIGNS_KEY || event.key === null || event.key.startsWith(RECOVERY_PREFIX))) refresh();
  });

  return {
    open() {
      replacing = null;
      renaming = null;
      say('');
      refresh();
      if (!dialog.open) dialog.showModal();
      nameInput.focus();
    },
  };
}
