import { readItem, writeItem, type KeyValueStorage } from '../storage';
import { HINTS, type HintId } from './index';

/** Where the designer's preferences are kept between visits. */
export const DESIGNER_KEY = 'ripplet:designer';

/** What is remembered: the grid and snap toggles, and the hints the user dismissed. */
export interface DesignerPrefs {
  readonly grid: boolean;
  readonly snap: boolean;
  readonly dismissed: readonly HintId[];
}

export const defaultPrefs: DesignerPrefs = { grid: false, snap: false, dismissed: [] };

/** The preferences in stored text; anything unreadable counts as the defaults, field by field. */
export function parsePrefs(text: string | null): DesignerPrefs {
  if (text === null) return defaultPrefs;
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch {
    return defaultPrefs;
  }
  if (typeof value !== 'object' || value === null) return defaultPrefs;
  const record = value as Record<string, unknown>;
  const dismissed = Array.isArray(record.dismissed) ? HINTS.filter((hint) => (record.dismissed as unknown[]).includes(hint)) : [];
  return { grid: record.grid === true, snap: record.snap === true, dismissed };
}

export function loadPrefs(storage: KeyValueStorage | null): DesignerPrefs {
  const read = readItem(storage, DESIGNER_KEY);
  return read.ok ? parsePrefs(read.text) : defaultPrefs;
}

/** Stores the preferences; a storage fault only means they are forgotten at the next visit. */
export function savePrefs(storage: KeyValueStorage | null, prefs: DesignerPrefs): boolean {
  return writeItem(storage, DESIGNER_KEY, JSON.stringify(prefs)).ok;
}
