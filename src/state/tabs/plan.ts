import { designsEqual } from '../design';
import type { Design } from '../types';
import type { TabEntry } from './records';

/** A gone tab's design from this long ago or less is offered when the app starts without a link. */
export const OFFER_MS = 60 * 60 * 1000;

/** What to do with the other tabs' autosaves when a tab starts. */
export interface TabPlan {
  /** Gone tabs whose design is carried on (this tab opened the same design, it is saved, or a newer gone tab has it). */
  readonly remove: readonly TabEntry[];
  /** Gone tabs whose design no one carries on, newest first: each is kept in Saved designs before its key goes. */
  readonly keep: readonly TabEntry[];
  /** Of those, the ones from the last hour: offered to the user. */
  readonly offer: readonly TabEntry[];
}

export interface TabContext {
  /** This tab's id: its own entry is left alone. */
  readonly self: string;
  /** The ids of the tabs that are open now, or null when the browser cannot say (then a record's closed flag decides). */
  readonly live: ReadonlySet<string> | null;
  /** The design this tab opened with. */
  readonly opened: Design;
  readonly saved: readonly Design[];
  readonly now: number;
}

/**
 * Sorts the other tabs' entries: an open tab's are never touched; a gone tab's design is removed only where an
 * equal design lives on, and otherwise kept (and, from the last hour, offered). Pure: the caller acts on it.
 */
export function planTabs(entries: readonly TabEntry[], context: TabContext): TabPlan {
  const { self, live, opened, saved, now } = context;
  const gone = entries
    .filter(({ record }) => record.tab !== self && !(live === null ? !record.closed : live.has(record.tab)))
    .sort((a, b) => b.record.at - a.record.at || (a.key < b.key ? -1 : 1));
  const remove: TabEntry[] = [];
  const keep: TabEntry[] = [];
  for (const entry of gone) {
    const { design } = entry.record;
    const carried = designsEqual(design, opened) || saved.some((s) => designsEqual(s, design)) || keep.some((k) => designsEqual(k.record.design, design));
    (carried ? remove : keep).push(entry);
  }
  return { remove, keep, offer: keep.filter(({ record }) => now - record.at <= OFFER_MS) };
}
