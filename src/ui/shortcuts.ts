import type { Dispatch } from './view';

/** Undo and redo from the keyboard: Ctrl/Cmd+Z, Shift+Ctrl/Cmd+Z and Ctrl+Y. */
export function bindShortcuts(target: Window, dispatch: Dispatch): () => void {
  const onKey = (event: KeyboardEvent): void => {
    if (!(event.ctrlKey || event.metaKey) || event.altKey) return;
    if (isTextField(event.target)) return;
    const key = event.key.toLowerCase();
    if (key === 'z') dispatch({ type: event.shiftKey ? 'redo' : 'undo' }, event);
    else if (key === 'y' && !event.shiftKey) dispatch({ type: 'redo' }, event);
    else return;
    event.preventDefault();
  };
  target.addEventListener('keydown', onKey);
  return () => target.removeEventListener('keydown', onKey);
}

// Text fields keep their own undo.
function isTextField(target: EventTarget | null): boolean {
  return target instanceof HTMLInputElement && (target.type === 'text' || target.type === 'number')
    || target instanceof HTMLTextAreaElement;
}
