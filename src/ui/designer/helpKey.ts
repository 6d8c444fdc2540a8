/**
 * Calls open on "?", except while typing in a field or while another dialog is open; `isOpen` says whether the
 * shortcuts dialog itself is the open one.
 */
export function bindHelpKey(target: Window, open: () => void, isOpen: () => boolean): void {
  target.addEventListener('keydown', (event) => {
    if (event.key !== '?' || event.ctrlKey || event.metaKey || event.altKey || event.defaultPrevented) return;
    const active = event.target;
    if (active instanceof HTMLInputElement && active.type !== 'checkbox' && active.type !== 'range' && active.type !== 'radio') return;
    if (active instanceof HTMLTextAreaElement || active instanceof HTMLSelectElement) return;
    if (target.document.querySelector('dialog[open]') !== null && !isOpen()) return;
    event.preventDefault();
    open();
  });
}
