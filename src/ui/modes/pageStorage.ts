import type { KeyValueStorage } from '../../state/persist';

/** A storage that forgets everything when the page closes: a page inside someone else's site keeps no work. */
export function memoryStorage(): KeyValueStorage {
  const items = new Map<string, string>();
  return {
    getItem: (key) => items.get(key) ?? null,
    setItem: (key, value) => void items.set(key, String(value)),
    removeItem: (key) => void items.delete(key),
    key: (index) => [...items.keys()][index] ?? null,
    get length() {
      return items.size;
    },
  };
}

/** The browser's local storage, or null where reading it throws (private mode, storage blocked). */
function localStorageOf(win: Window): Storage | null {
  try {
    return win.localStorage;
  } catch {
    return null;
  }
}

/**
 * Where the page keeps the user's work. An embed keeps nothing (its design is the link's), and a page framed by
 * another site whose browser refuses it storage keeps its work in memory: a reader of the host page can do nothing
 * about either, so neither gets a banner. Only a top-level page without storage (null) warns the user.
 */
export function pageStorage(win: Window, embed: boolean): KeyValueStorage | null {
  if (embed) return memoryStorage();
  const local = localStorageOf(win);
  if (local !== null) return local;
  return win.self !== win.top ? memoryStorage() : null;
}
