import { moveAside, STORED_AUTOSAVE } from './recovery';
import type { DesignResult, Failure, Result } from './result';
import { readRecord, recordText, type StoredRecord } from './storedRecord';
import { readItem, writeItem, type KeyValueStorage } from './storage';
import { writeTabRecord } from './tabs/records';
import type { Design } from './types';
import { t } from '../i18n/catalog';

/** The shared "last design": what a tab opened without a link starts with. */
export const AUTOSAVE_KEY = 'ripplet/autosave';
const WHAT = STORED_AUTOSAVE;

/**
 * The shared last design, or null when there is none. A damaged one is set aside (listed as damaged) so that
 * the next write does not destroy it; the warning says so.
 */
export function readLastDesign(storage: KeyValueStorage | null, now: number): Result<{ readonly record: StoredRecord | null; readonly warning?: string }> {
  const read = readItem(storage, AUTOSAVE_KEY);
  if (!read.ok) return read;
  if (read.text === null) return { ok: true, record: null };
  const record = readRecord(read.text, t('refuse.what.autosave'));
  // A date in the future (a wrong clock when it was written) counts as now: it must not outrank every later edit.
  if (record.ok) return { ok: true, record: { ...record.record, at: Math.min(record.record.at, now) } };
  const moved = moveAside(storage, AUTOSAVE_KEY, { what: WHAT, raw: read.text, at: now });
  const warning = t(moved.ok ? 'storage.setAside' : 'storage.ignored', { error: record.error });
  return { ok: true, record: null, warning };
}

export interface Autosave {
  /** Queues a write of a design edited at `at` (now by default); returns a storage warning not reported before, or null. */
  save(design: Design, at?: number): Failure | null;
  /** Writes the design this tab opened with as its own, dated `at`, without claiming to be the newest edit (before any edit only). */
  adopt(design: Design, at: number): void;
  /** Writes the queued design now. */
  flush(): Result;
  /** The tab is going (pagehide): what is queued is written and the tab's record marked closed. */
  close(): Result;
  /** The tab is back (pageshow from the back-forward cache): its record is open again. */
  reopen(): void;
  load(): DesignResult;
}

export interface AutosaveOptions {
  readonly delayMs: number;
  readonly onFault?: (fault: Failure) => void;
  /** This tab's id; '' writes the shared last design alone. */
  readonly tab?: string;
  readonly now?: () => number;
  /** How long after a failed write it is tried again. */
  readonly retryMs?: number;
}

/**
 * Keeps this tab's newest design under its own key and, when it is the newest edit of all tabs, under the shared
 * 'ripplet/autosave'. A change is written delayMs after the first unsaved one, so that a long drag is saved along
 * the way; a failed write is tried again every retryMs until it succeeds or a newer edit replaces it. The shared key is never given a design older than the one another tab wrote there (a tab closed just
 * after an edit flushes over nothing newer): that tab's own key keeps the older one. A storage fault is passed
 * to onFault once (until a write succeeds again).
 */
export function createAutosave(storage: KeyValueStorage | null, { delayMs, onFault, tab = '', now = Date.now, retryMs = 2000 }: AutosaveOptions): Autosave {
  let pending: { readonly design: Design; readonly at: number } | null = null;
  let current: StoredRecord | null = null;
  let timer: ReturnType<typeof setTimeout> | null = null;
  let writtenOwn = '';
  let writtenShared = '';
  let unreported: Failure | null = null;
  let reported = '';

  const fault = (result: Result): Result => {
    if (result.ok) {
      reported = '';
    } else if (result.error !== reported) {
      // A write that fails from the timer is told at once when someone listens, else with the next save.
      if (onFault) {
        reported = result.error;
        onFault(result);
      } else {
        unreported = result;
      }
    }
    return result;
  };

  const writeOwn = (record: StoredRecord): Result => {
    if (tab === '') return { ok: true };
    const text = recordText(record);
    if (text === writtenOwn) return { ok: true };
    const result = writeTabRecord(storage, record);
    if (result.ok) writtenOwn = text;
    return result;
  };

  /** Whether the shared key may take this record: nothing there, this tab's, or older (a damaged one is set aside). */
  const mayReplaceShared = (record: StoredRecord): boolean => {
    const read = readItem(storage, AUTOSAVE_KEY);
    if (!read.ok || read.text === null) return true;
    const stored = readRecord(read.text, t('refuse.what.autosave'));
    if (!stored.ok) return moveAside(storage, AUTOSAVE_KEY, { what: WHAT, raw: read.text, at: now() }).ok;
    return stored.record.tab === tab || Math.min(stored.record.at, now()) <= record.at;
  };

  const writeShared = (record: StoredRecord): Result => {
    const text = recordText({ ...record, closed: false });
    if (text === writtenShared || !mayReplaceShared(record)) return { ok: true };
    const result = writeItem(storage, AUTOSAVE_KEY, text, 'autosaving');
    if (result.ok) writtenShared = text;
    return result;
  };

  function flush(): Result {
    if (timer !== null) clearTimeout(timer);
    timer = null;
    if (pending === null) return { ok: true };
    const edit = pending;
    current = { design: edit.design, tab, at: edit.at, closed: false };
    pending = null;
    const own = writeOwn(current);
    const result = fault(own.ok ? writeShared(current) : own);
    // A failed write is tried again, less often, so that the design is saved once storage works again.
    if (!result.ok && pending === null && storage !== null) {
      pending = edit;
      timer = setTimeout(flush, retryMs);
    }
    return result;
  }

  return {
    save(design, at = now()) {
      pending = { design, at };
      if (timer === null) timer = setTimeout(flush, delayMs);
      const unsaid = unreported;
      unreported = null;
      if (unsaid !== null) reported = unsaid.error;
      return unsaid;
    },
    adopt(design, at) {
      // Only before this tab has a design of its own: an edit, written or waiting, is newer.
      if (pending !== null || current !== null) return;
      current = { design, tab, at, closed: false };
      fault(writeOwn(current));
    },
    flush,
    close() {
      const flushed = flush();
      if (current === null) return flushed;
      current = { ...current, closed: true };
      return writeOwn(current);
    },
    reopen() {
      if (current !== null && current.closed) {
        current = { ...current, closed: false };
        fault(writeOwn(current));
      }
    },
    load() {
      const read = readItem(storage, AUTOSAVE_KEY);
      if (!read.ok) return read;
      if (read.text === null) return { ok: false, error: t('refuse.autosave.none') };
      const record = readRecord(read.text, t('refuse.what.autosave'));
      return record.ok ? { ok: true, design: record.record.design } : record;
    },
  };
}
