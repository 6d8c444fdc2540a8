/** Each open tab holds a Web Lock of this name for its whole life; the browser drops it when the tab goes, even by a crash. */
const LOCK_PREFIX = 'ripplet/tab/';

/** A new id for this tab: every page load is a tab of its own (a reload adopts its old record by design). */
export function newTabId(page: Window): string {
  const crypto = page.crypto;
  if (typeof crypto?.randomUUID === 'function') return crypto.randomUUID();
  return `${Date.now().toString(36)}-${Math.random().toString(36).slice(2, 10)}`;
}

/** Holds this tab's lock until the page goes. */
export function holdTabLock(page: Window, tab: string): void {
  const locks = page.navigator.locks;
  if (typeof locks?.request !== 'function') return;
  locks.request(`${LOCK_PREFIX}${tab}`, () => new Promise<void>(() => {})).catch(() => {});
}

/** The ids of the tabs open now, or null when the browser cannot tell (no Web Locks). */
export async function liveTabs(page: Window): Promise<ReadonlySet<string> | null> {
  const locks = page.navigator.locks;
  if (typeof locks?.query !== 'function') return null;
  try {
    const snapshot = await locks.query();
    const names = [...(snapshot.held ?? []), ...(snapshot.pending ?? [])].map((lock) => lock.name ?? '');
    return new Set(names.filter((name) => name.startsWith(LOCK_PREFIX)).map((name) => name.slice(LOCK_PREFIX.length)));
  } catch {
    return null;
  }
}
