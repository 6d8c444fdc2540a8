import { moveAside, STORED_OTHER_TAB } from '../recovery';
import { readRecord, recordText, type StoredRecord } from '../storedRecord';
import type { Result } from '../result';
import { keysWithPrefix, readItem, removeItem, writeItem, type KeyValueStorage } from '../storage';
import { t } from '../../i18n/catalog';

/** Each tab autosaves under its own key: ripplet/tab/<id>. */
export const TAB_PREFIX = 'ripplet/tab/';

export const tabKey = (tab: string): string => `${TAB_PREFIX}${tab}`;

/** A tab's record and the key it is stored under. */
export interface TabEntry {
  readonly key: string;
  readonly record: StoredRecord;
}

/**
 * Every tab's stored record. A damaged one is set aside (and listed as damaged) so that it never blocks the
 * others; `setAside` says which were.
 */
export function readTabEntries(storage: KeyValueStorage | null, now: number): Result<{ readonly entries: readonly TabEntry[]; readonly setAside: readonly string[] }> {
  const keys = keysWithPrefix(storage, TAB_PREFIX);
  if (!keys.ok) return keys;
  const entries: TabEntry[] = [];
  const setAside: string[] = [];
  for (const key of keys.keys) {
    const read = readItem(storage, key);
    if (!read.ok || read.text === null) continue;
    const record = readRecord(read.text, t('refuse.what.otherTab'));
    if (record.ok) entries.push({ key, record: { ...record.record, at: Math.min(record.record.at, now) } });
    else if (moveAside(storage, key, { what: STORED_OTHER_TAB, raw: read.text, at: now }).ok) setAside.push(t('refuse.tab.setAside', { error: record.error }));
  }
  return { ok: true, entries, setAside };
}

export function writeTabRecord(storage: KeyValueStorage | null, record: StoredRecord): Result {
  return writeItem(storage, tabKey(record.tab), recordText(record), 'autosaving');
}

export function removeTabEntry(storage: KeyValueStorage | null, key: string): Result {
  return key.startsWith(TAB_PREFIX) ? removeItem(storage, key) : { ok: false, error: t('refuse.tab.notTab', { key }) };
}
