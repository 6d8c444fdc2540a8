import { deleteDesign, type KeyValueStorage } from '../../state/persist';
import type { Design } from '../../state/types';
import { appendElement, uniqueId } from '../dom';
import { schemeName, schemeParamsText } from '../format/scheme';
import type { Notify } from '../toolbar/copyLink';
import { t } from '../../i18n/catalog';

/** A gone tab's design, kept in Saved designs under `name`. */
export interface RecoveredDesign {
  readonly name: string;
  readonly design: Design;
}

/** "Pitolli (h = 0.5, N = 2, M = 3), 5 points, closed": enough to tell two designs apart. */
export function designSummary(design: Design): string {
  const count = design.points.length;
  return t('files.recovery.summary', { scheme: schemeName(design.scheme), params: schemeParamsText(design.scheme), points: t('files.recovery.points', { count }), shape: t(design.closed ? 'files.recovery.closed' : 'files.recovery.open') });
}

/**
 * Offers, at start, the designs of tabs closed in the last hour that nobody saved, as Desmos and Excalidraw
 * recover unsaved work. They are already kept in Saved designs; here each can be opened, or deleted.
 */
export function showRecoveryDialog(parent: HTMLElement, recovered: readonly RecoveredDesign[], options: {
  readonly storage: KeyValueStorage | null;
  readonly notify: Notify;
  readonly load: (design: Design, name: string) => void;
}): HTMLDialogElement {
  const button = (into: HTMLElement, text: string, label: string, onClick: () => void): HTMLButtonElement => {
    const node = appendElement('button', into, undefined, text);
    node.type = 'button';
    node.setAttribute('aria-label', label);
    node.addEventListener('click', onClick);
    return node;
  };

  const dialog = appendElement('dialog', parent, 'saved-designs recovery');
  const headingId = uniqueId('recovery');
  dialog.setAttribute('aria-labelledby', headingId);
  appendElement('h2', dialog, 'saved-heading', t('files.recovery.heading')).id = headingId;
  const count = recovered.length;
  appendElement('p', dialog, 'saved-note', t('files.recovery.note', { count }));
  const status = appendElement('p', dialog, 'saved-status');
  status.setAttribute('role', 'status');
  const list = appendElement('ul', dialog, 'saved-list');
  for (const { name, design } of recovered) {
    const item = appendElement('li', list, 'saved-item');
    const text = appendElement('span', item, 'saved-name', name);
    appendElement('span', text, 'saved-summary', designSummary(design));
    button(item, t('files.saved.open'), t('files.saved.openNamed', { name }), () => {
      dialog.close();
      options.load(design, name);
    });
    button(item, t('files.saved.delete'), t('files.saved.deleteNamed', { name }), () => {
      const done = deleteDesign(options.storage, name);
      if (!done.ok) {
        status.textContent = done.error;
        options.notify('warning', done.error);
        return;
      }
      item.remove();
      status.textContent = t('files.saved.deletedNamed', { name });
      if (list.childElementCount === 0) dialog.close();
    });
  }
  const actions = appendElement('div', dialog, 'saved-actions');
  button(actions, t('files.recovery.keep'), t('files.recovery.keep'), () => dialog.close());
  dialog.addEventListener('close', () => dialog.remove());
  dialog.showModal();
  return dialog;
}
