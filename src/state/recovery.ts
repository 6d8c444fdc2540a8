import type { Result } from './result';
import { keysWithPrefix, readItem, removeItem, writeItem, type KeyValueStorage } from './storage';
import { t } from '../i18n/catalog';

/*
 * Damaged stored values are never overwritten and never block the rest: each is set aside, exactly as it was
 * stored, under ripplet/recovery/<time>/<what>, where it is listed as damaged until the user deletes it.
 */

export const RECOVERY_PREFIX = 'ripplet/recovery/';

// What a value set aside was is part of its key, so it is stored in English whatever the page's language; the
// list of damaged entries says it in the page's language (shownName).
export const STORED_AUTOSAVE = 'the autosave';
export const STORED_SAVED_DESIGNS = 'the saved designs';
export const STORED_OTHER_TAB = "another tab's autosave";
export const storedDesign = (name: string): string => `the saved design '${name}'`;
export const storedDesignNumber = (index: number): string => `saved design ${index}`;

/** The stored English of what a value was, in the page's language; a name this version did not write, as it is. */
function shownName(stored: string): string {
  if (stored === STORED_AUTOSAVE) return t('refuse.what.autosave');
  if (stored === STORED_SAVED_DESIGNS) return t('refuse.what.savedDesigns');
  if (stored === STORED_OTHER_TAB) return t('refuse.what.otherTab');
  const named = /^the saved design '([\s\S]*)'$/.exec(stored);
  if (named !== null) return t('errors.saved.entryNamed', { name: named[1]! });
  const numbered = /^saved design (\d+)$/.exec(stored);
  return numbered === null ? stored : t('errors.saved.entryNumber', { index: numbered[1]! });
}

/** A damaged value set aside: where it came from, when, and its text as it was stored. */
export interface DamagedEntry {
  readonly key: string;
  /** What it was, in words (stored in English, listed in the page's language): "the autosave", "the saved design 'Square'". */
  readonly what: string;
  readonly at: number;
  readonly raw: string;
}

/** The recovery key for a value set aside at `at` (ms), with a suffix when the key is taken. */
function freeKey(storage: KeyValueStorage | null, at: number, what: string): string {
  const base = `${RECOVERY_PREFIX}${String(Math.floor(at)).padStart(15, '0')}/${encodeURIComponent(what)}`;
  for (let i = 1; ; i++) {
    const key = i === 1 ? base : `${base}~${i}`;
    const read = readItem(storage, key);
    if (!read.ok || read.text === null) return key;
  }
}

/** Keeps `raw` under a new recovery key; `what` says what it was. */
export function setAside(storage: KeyValueStorage | null, what: string, raw: string, at: number): Result<{ readonly key: string }> {
  const key = freeKey(storage, at, what);
  const written = writeItem(storage, key, raw);
  return written.ok ? { ok: true, key } : written;
}

/** Sets the value under `key` aside and removes it, so that the key works again; nothing is removed unless kept. */
export function moveAside(storage: KeyValueStorage | null, key: string, { what, raw, at }: Omit<DamagedEntry, 'key'>): Result {
  const kept = setAside(storage, what, raw, at);
  return kept.ok ? removeItem(storage, key) : kept;
}

function entryOf(key: string, raw: string): DamagedEntry {
  const [time = '0', what = ''] = key.slice(RECOVERY_PREFIX.length).split('/');
  let name: string;
  try {
    name = decodeURIComponent(what.replace(/~\d+$/, ''));
  } catch {
    name = what;
  }
  return { key, what: name === '' ? t('errors.recovery.storedValue') : shownName(name), at: Number(time) || 0, raw };
}

/** Every value set aside, oldest first. */
export function listDamaged(storage: KeyValueStorage | null): Result<{ readonly entries: readonly DamagedEntry[] }> {
  const keys = keysWithPrefix(storage, RECOVERY_PREFIX);
  if (!keys.ok) return keys;
  const entries: DamagedEntry[] = [];
  for (const key of keys.keys) {
    const read = readItem(storage, key);
    if (read.ok && read.text !== null) entries.push(entryOf(key, read.text));
  }
  return { ok: true, entries };
}

/** Deletes a value set aside. */
export function deleteDamaged(storage: KeyValueStorage | null, key: string): Result {
  if (!key.startsWith(RECOVERY_PREFIX)) return { ok: false, error: t('errors.recovery.notDamaged', { key }) };
  return removeItem(storage, key);
}
