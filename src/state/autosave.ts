import { validateDesign } from './design';
import type { DesignResult, Failure, Result } from './result';
import { parseUntrustedJson } from './safeJson';
import { readItem, writeItem, type KeyValueStorage } from './storage';
import type { Design } from './types';

export const AUTOSAVE_KEY = 'ripplet/autosave';
const FORMAT = 'ripplet/1';
const MAX_STORED_LENGTH = 16 * 2 ** 20;

/** Reads a stored {format: 'ripplet/1', design} record: the design, null when nothing is stored, or a warning. */
export function readStoredDesign(storage: KeyValueStorage | null, key: string, what: string): Result<{ readonly design: Design | null }> {
  const read = readItem(storage, key);
  if (!read.ok) return read;
  if (read.text === null) return { ok: true, design: null };
  const parsed = parseUntrustedJson(read.text, MAX_STORED_LENGTH, what);
  if (!parsed.ok) return { ok: false, error: `${parsed.error}; it was ignored` };
  const record = parsed.value;
  if (typeof record !== 'object' || record === null || (record as Record<string, unknown>).format !== FORMAT) {
    return { ok: false, error: `${what} is not a '${FORMAT}' record; it was ignored` };
  }
  const design = validateDesign((record as Record<string, unknown>).design);
  return design.ok ? design : { ok: false, error: `${what} is damaged (${design.error}); it was ignored` };
}

/** The text stored for a design: the design wrapped with the format version. */
export function storedText(design: Design): string {
  return JSON.stringify({ format: FORMAT, design });
}

export interface Autosave {
  /** Queues a write; returns a storage warning not reported before, or null. */
  save(design: Design): Failure | null;
  /** Writes the queued design now (on pagehide). */
  flush(): Result;
  load(): DesignResult;
}

/**
 * Keeps the newest design under 'ripplet/autosave'. A change is written delayMs after the first unsaved one,
 * so that a long drag is saved along the way rather than only when it ends; an unchanged text is not rewritten.
 * A storage fault is passed to onFault once (until a write succeeds again).
 */
export function createAutosave(
  storage: KeyValueStorage | null,
  { delayMs, onFault }: { readonly delayMs: number; readonly onFault?: (fault: Failure) => void },
): Autosave {
  let pending: Design | null = null;
  let timer: ReturnType<typeof setTimeout> | null = null;
  let written = '';
  let unreported: Failure | null = null;
  let reported = '';

  function flush(): Result {
    if (timer !== null) clearTimeout(timer);
    timer = null;
    if (pending === null) return { ok: true };
    const text = storedText(pending);
    pending = null;
    if (text === written) return { ok: true };
    const result = writeItem(storage, AUTOSAVE_KEY, text);
    if (result.ok) {
      written = text;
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
  }

  return {
    save(design) {
      pending = design;
      if (timer === null) timer = setTimeout(flush, delayMs);
      const fault = unreported;
      unreported = null;
      if (fault !== null) reported = fault.error;
      return fault;
    },
    flush,
    load() {
      const read = readStoredDesign(storage, AUTOSAVE_KEY, 'the autosave');
      if (!read.ok) return read;
      return read.design === null ? { ok: false, error: 'there is no autosaved design' } : { ok: true, design: read.design };
    },
  };
}
