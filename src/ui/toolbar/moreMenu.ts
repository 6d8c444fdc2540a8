import { textButton, uniqueId } from '../dom';
import { setAttr } from '../draw/domWrites';
import { t } from '../../i18n/catalog';

/**
 * The toolbar's More button: on a narrow screen the toolbar keeps one row (Undo, Redo and, on a tablet, the View
 * group), and the groups marked `data-fold` (toolbar.css says from which width) open under it as a disclosure.
 * Escape, a second press or a press outside the toolbar closes it; opening moves focus to its first button, closing
 * with Escape puts focus back on More. On a wide screen the button is not shown and every group stands in the row.
 */
export function createMoreMenu(toolbar: HTMLElement): { readonly keepLast: () => void } {
  const doc = toolbar.ownerDocument;
  const more = textButton(toolbar, t('toolbar.more'), 'toolbar-more', () => setOpen(!isOpen(), true));
  more.title = t('toolbar.more.title');
  more.setAttribute('aria-expanded', 'false');

  const isOpen = (): boolean => toolbar.hasAttribute('data-more-open');
  // The folded groups get ids as they join, so that More names what it controls.
  const folded = (): HTMLElement[] => [...toolbar.querySelectorAll<HTMLElement>(':scope > .toolbar-group[data-fold]')];
  const hiddenNow = (): HTMLElement[] => folded().filter((group) => group.getClientRects().length === 0);
  function setOpen(open: boolean, focusInside: boolean): void {
    // What a closed menu hides depends on the width: only those groups open under More.
    const shown = open ? hiddenNow() : [];
    for (const group of folded()) group.toggleAttribute('data-more-item', shown.includes(group));
    toolbar.toggleAttribute('data-more-open', open);
    more.setAttribute('aria-expanded', String(open));
    if (open && focusInside) shown[0]?.querySelector<HTMLElement>('button:not(:disabled), input')?.focus();
  }

  toolbar.addEventListener('keydown', (event) => {
    if (event.key !== 'Escape' || !isOpen()) return;
    // Handled here: neither a gesture's cancel nor presentation mode's Escape should also take it.
    event.preventDefault();
    event.stopPropagation();
    setOpen(false, false);
    more.focus();
  });
  // A menu closes once one of its actions is taken. Focus stays where the action put it (a dialog), or, if it
  // would be left on a button no longer shown, goes back to More.
  toolbar.addEventListener('click', (event) => {
    if (!isOpen() || !(event.target instanceof Element) || event.target.closest('[data-more-item] button') === null) return;
    const focused = doc.activeElement;
    setOpen(false, false);
    if (focused instanceof HTMLElement && toolbar.contains(focused) && focused.getClientRects().length === 0) more.focus();
  });
  doc.addEventListener('pointerdown', (event) => {
    if (isOpen() && event.target instanceof Node && !toolbar.contains(event.target) && doc.contains(event.target)) setOpen(false, false);
  });

  return {
    // Groups built after the toolbar's own (the View group) join after More in the document: More goes back last,
    // so that the focus order is the order on screen.
    keepLast() {
      if (toolbar.lastElementChild !== more) toolbar.append(more);
      for (const group of folded()) if (group.id === '') group.id = uniqueId('toolbar-group');
      setAttr(more, 'aria-controls', folded().map((group) => group.id).join(' '));
    },
  };
}
