import type { Dispatch } from './view';

/** Undo and redo from the keyboard: Ctrl/Cmd+Z, Shift+Ctrl/Cmd+Z and Ctrl+Y. */
export function bindShortcuts(target: Window, dispatch: Dispatch): () => void {
  const onKey = (event: KeyboardEvent): void => {
    if (isTextField(event.target)) return;
    const step = historyKey(event);
    if (step === null) return;
    dispatch({ type: step }, event);
    event.preventDefault();
  };
  target.addEventListener('keydown', onKey);
  return () => target.removeEventListener('keydown', onKey);
}

/** The history step a key press asks for: Ctrl/Cmd+Z undo, Shift+Ctrl/Cmd+Z and Ctrl/Cmd+Y redo; null for any other. */
export function historyKey(event: Pick<KeyboardEvent, 'key' | 'ctrlKey' | 'metaKey' | 'altKey' | 'shiftKey'>): 'history/undo' | 'history/redo' | null {
  if (!(event.ctrlKey || event.metaKey) || event.altKey) return null;
  const key = event.key.toLowerCase();
  if (key === 'z') return event.shiftKey ? 'history/redo' : 'history/undo';
  return key === 'y' && !event.shiftKey ? 'history/redo' : null;
}

// Text fields keep their own undo.
function isTextField(target: EventTarget | null): boolean {
  return target instanceof HTMLInputElement && (target.type === 'text' || target.type === 'number')
    || target instanceof HTMLTextAreaElement;
}
