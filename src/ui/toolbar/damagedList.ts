import { deleteDamaged, listDamaged, type DamagedEntry, type KeyValueStorage } from '../../state/persist';
import { shortTime } from '../format/shortTime';
import { t } from '../../i18n/catalog';

/**
 * The Saved designs dialog's "Damaged" section: every stored value that could not be read, kept as it was
 * under its recovery key, each with Delete. Hidden while there are none.
 */
export function createDamagedList(parent: HTMLElement, storage: KeyValueStorage | null, onFault: (text: string) => void, onDeleted: (entry: DamagedEntry) => void) {
  const doc = parent.ownerDocument;
  const section = doc.createElement('section');
  section.className = 'saved-damaged';
  section.setAttribute('aria-label', t('files.damaged.heading'));
  const heading = doc.createElement('h3');
  heading.className = 'saved-subheading';
  heading.textContent = t('files.damaged.heading');
  const note = doc.createElement('p');
  note.className = 'saved-note';
  note.textContent = t('files.damaged.note');
  const list = doc.createElement('ul');
  list.className = 'saved-list';
  section.append(heading, note, list);
  parent.append(section);

  function row(entry: DamagedEntry): HTMLLIElement {
    const item = doc.createElement('li');
    item.className = 'saved-item saved-item-damaged';
    const name = doc.createElement('span');
    name.className = 'saved-name';
    name.textContent = t('files.damaged.entry', { what: entry.what });
    const when = doc.createElement('span');
    when.className = 'saved-when';
    when.textContent = entry.at > 0 ? t('files.damaged.setAside', { time: shortTime(entry.at) }) : '';
    const remove = doc.createElement('button');
    remove.type = 'button';
    remove.textContent = t('files.saved.delete');
    remove.setAttribute('aria-label', t('files.damaged.deleteNamed', { what: entry.what }));
    remove.addEventListener('click', () => {
      const done = deleteDamaged(storage, entry.key);
      if (!done.ok) return onFault(done.error);
      onDeleted(entry);
      refresh();
    });
    item.append(name, when, remove);
    return item;
  }

  function refresh(): void {
    const listed = listDamaged(storage);
    const entries = listed.ok ? listed.entries : [];
    list.replaceChildren(...entries.map(row));
    section.hidden = entries.length === 0;
  }

  return { refresh };
}
