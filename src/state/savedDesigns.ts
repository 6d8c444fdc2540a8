import * as v from 'valibot';
import { designsEqual, validateDesign } from './design';
import { clause, issueText, PARSE_CONFIG } from './messages';
import { moveAside, setAside, storedDesign, storedDesignNumber, STORED_SAVED_DESIGNS } from './recovery';
import type { DesignResult, Failure, Result } from './result';
import { parseUntrustedJson } from './safeJson';
import { readItem, writeItem, type KeyValueStorage } from './storage';
import type { Design } from './types';
import { MAX_DESIGN_NAME_LENGTH, MAX_SAVED_DESIGNS, MAX_SAVED_DESIGNS_LENGTH } from '../core/budgets';
import { t } from '../i18n/catalog';

// The user's named designs, stored together as {format: 'ripplet/1', designs: [{name, design}, …]}.
// A list, not an object keyed by name, so that no name can collide with an object's own properties.
// Each entry is checked on its own: a damaged one is set aside (recovery.ts) and the others keep working.

export const DESIGNS_KEY = 'ripplet/designs';
const FORMAT = 'ripplet/1';

interface Entry {
  readonly name: string;
  readonly design: Design;
}

/** The good entries, the damaged ones that could not be set aside (kept as they are), and what was set aside. */
interface Entries {
  readonly entries: readonly Entry[];
  readonly carried: readonly unknown[];
  readonly setAside: readonly string[];
}

const listSchema = v.object({
  format: v.literal(FORMAT, () => t('errors.schema.format', { format: FORMAT })),
  designs: v.array(v.unknown(), () => t('errors.schema.list', { name: 'designs' })),
});

const entrySchema = v.strictObject({ name: v.string(() => t('errors.schema.text', { name: 'name' })), design: v.unknown() }, (issue) => {
  if (issue.expected === 'never') return t('errors.schema.entryUnknownKey', { key: String(issue.input) });
  const key = issue.path?.[issue.path.length - 1]?.key;
  return key !== undefined && issue.input === undefined ? t('errors.schema.missing', { key: String(key) }) : t('errors.schema.entryShape');
});

// Bidirectional controls (embeddings, overrides, isolates, marks) would show a name reversed or reordered.
const BIDI_CONTROLS = /[\u061C\u200E\u200F\u202A-\u202E\u2066-\u2069]/g;

/** A name as it is stored and shown: without bidirectional controls, and trimmed. */
export function cleanName(name: string): string {
  return name.replace(BIDI_CONTROLS, '').trim();
}

function nameError(name: string): string | null {
  const trimmed = cleanName(name);
  if (trimmed === '') return t('errors.saved.emptyName');
  if (trimmed.length > MAX_DESIGN_NAME_LENGTH) return t('errors.saved.longName', { max: String(MAX_DESIGN_NAME_LENGTH), length: String(trimmed.length) });
  return null;
}

/** Why one stored entry cannot be used, or its name and design. */
function readEntry(item: unknown, taken: ReadonlySet<string>): { readonly ok: true; readonly entry: Entry } | (Failure & { readonly name?: string }) {
  const parsed = v.safeParse(entrySchema, item, PARSE_CONFIG);
  if (!parsed.success) return { ok: false, error: issueText(parsed.issues) };
  const name = parsed.output.name.replace(BIDI_CONTROLS, '');
  const error = nameError(name) ?? (name !== name.trim() ? t('errors.saved.spacedName') : taken.has(name) ? t('errors.saved.sameName') : null);
  if (error !== null) return { ok: false, error, name };
  const design = validateDesign(parsed.output.design);
  return design.ok ? { ok: true, entry: { name, design: design.design } } : { ok: false, error: t('errors.saved.design', { error: design.error }), name };
}

function writeEntries(storage: KeyValueStorage | null, entries: readonly Entry[], carried: readonly unknown[] = []): Result {
  return writeItem(storage, DESIGNS_KEY, JSON.stringify({ format: FORMAT, designs: [...entries, ...carried] }));
}

/** Reads the list, setting aside a damaged list or damaged entries so that the rest can be used and saved to. */
function readEntries(storage: KeyValueStorage | null, now = Date.now()): Result<Entries> {
  const read = readItem(storage, DESIGNS_KEY);
  if (!read.ok) return read;
  if (read.text === null) return { ok: true, entries: [], carried: [], setAside: [] };
  const parsed = parseUntrustedJson(read.text, MAX_SAVED_DESIGNS_LENGTH, t('refuse.what.savedDesigns'));
  const list = parsed.ok ? v.safeParse(listSchema, parsed.value, PARSE_CONFIG) : null;
  if (list === null || !list.success) {
    const why = parsed.ok ? t('errors.saved.listDamaged', { why: list === null ? '' : issueText(list.issues) }) : parsed.error;
    const moved = moveAside(storage, DESIGNS_KEY, { what: STORED_SAVED_DESIGNS, raw: read.text, at: now });
    if (!moved.ok) return { ok: false, error: t('errors.saved.notSetAside', { why: clause(why), error: clause(moved.error) }) };
    return { ok: true, entries: [], carried: [], setAside: [t('errors.saved.listSetAside', { why: clause(why) })] };
  }
  const entries: Entry[] = [];
  const carried: unknown[] = [];
  const setAsideNotes: string[] = [];
  list.output.designs.forEach((item, index) => {
    const entry = readEntry(item, new Set(entries.map((e) => e.name)));
    if (entry.ok) {
      entries.push(entry.entry);
      return;
    }
    const what = entry.name === undefined ? storedDesignNumber(index + 1) : storedDesign(entry.name.slice(0, MAX_DESIGN_NAME_LENGTH));
    // `what` names the entry in the storage key, in English whatever the page's language; `shown` is the notice's.
    const shown = entry.name === undefined ? t('errors.saved.entryNumber', { index: String(index + 1) }) : t('errors.saved.entryNamed', { name: entry.name.slice(0, MAX_DESIGN_NAME_LENGTH) });
    const kept = setAside(storage, what, JSON.stringify(item), now);
    if (kept.ok) setAsideNotes.push(t('errors.saved.entrySetAside', { what: shown, error: clause(entry.error) }));
    else carried.push(item);
  });
  // If this write fails, the entries set aside are still in the list too; the next write leaves them out.
  if (setAsideNotes.length > 0) writeEntries(storage, entries, carried);
  return { ok: true, entries, carried, setAside: setAsideNotes };
}

/** The saved designs in the order they were first saved, and what was set aside while reading them. */
export function listSaved(storage: KeyValueStorage | null): Result<{ readonly entries: readonly Entry[]; readonly setAside: readonly string[] }> {
  const read = readEntries(storage);
  return read.ok ? { ok: true, entries: read.entries, setAside: read.setAside } : read;
}

/** The names of the saved designs, in the order they were first saved. */
export function listDesigns(storage: KeyValueStorage | null): Result<{ readonly names: readonly string[] }> {
  const read = listSaved(storage);
  return read.ok ? { ok: true, names: read.entries.map((entry) => entry.name) } : read;
}

/** The list, for a write under `name` once the name is known to be valid; key is the name as it is stored (trimmed). */
function entriesFor(storage: KeyValueStorage | null, name: string): Result<Entries & { readonly key: string }> {
  const error = nameError(name);
  if (error !== null) return { ok: false, error };
  const read = readEntries(storage);
  return read.ok ? { ...read, key: cleanName(name) } : read;
}

/** Saves a design under a name, replacing a design of the same name. */
export function saveDesign(storage: KeyValueStorage | null, name: string, design: Design): Result {
  const read = entriesFor(storage, name);
  if (!read.ok) return read;
  const { key } = read;
  const exists = read.entries.some((entry) => entry.name === key);
  if (!exists && read.entries.length + read.carried.length >= MAX_SAVED_DESIGNS) return { ok: false, error: t('errors.saved.full', { max: String(MAX_SAVED_DESIGNS) }) };
  const entry = { name: key, design };
  return writeEntries(storage, exists ? read.entries.map((e) => (e.name === key ? entry : e)) : [...read.entries, entry], read.carried);
}

/** Gives a saved design a new name that no other saved design has. */
export function renameDesign(storage: KeyValueStorage | null, oldName: string, newName: string): Result {
  const read = entriesFor(storage, newName);
  if (!read.ok) return read;
  const { key } = read;
  if (!read.entries.some((entry) => entry.name === oldName)) return { ok: false, error: t('errors.saved.missing', { name: oldName }) };
  if (key === oldName) return { ok: true };
  if (read.entries.some((entry) => entry.name === key)) return { ok: false, error: t('errors.saved.exists', { name: key }) };
  return writeEntries(storage, read.entries.map((entry) => (entry.name === oldName ? { name: key, design: entry.design } : entry)), read.carried);
}

/** Removes a saved design. */
export function deleteDesign(storage: KeyValueStorage | null, name: string): Result {
  const read = readEntries(storage);
  if (!read.ok) return read;
  if (!read.entries.some((entry) => entry.name === name)) return { ok: false, error: t('errors.saved.missing', { name }) };
  return writeEntries(storage, read.entries.filter((entry) => entry.name !== name), read.carried);
}

/** The saved design of that name, validated as every loaded design is. */
export function openDesign(storage: KeyValueStorage | null, name: string): DesignResult {
  const read = readEntries(storage);
  if (!read.ok) return read;
  const entry = read.entries.find((e) => e.name === name);
  return entry === undefined ? { ok: false, error: t('errors.saved.missing', { name }) } : { ok: true, design: entry.design };
}

/** Saves a copy under `base`, or `base 2`, `base 3`, … unless an equal design is already saved under one of them. */
export function keepCopy(storage: KeyValueStorage | null, base: string, design: Design): Result<{ readonly name: string; readonly setAside: readonly string[] }> {
  const read = readEntries(storage);
  if (!read.ok) return read;
  // What reading the list set aside is said by whoever asked for the copy: no later read would find it again.
  const { setAside } = read;
  const byName = new Map(read.entries.map((entry) => [entry.name, entry.design]));
  for (let i = 1; i <= MAX_SAVED_DESIGNS + 1; i++) {
    const name = i === 1 ? base : `${base} ${i}`;
    const existing = byName.get(name);
    if (existing === undefined) {
      const saved = saveDesign(storage, name, design);
      return saved.ok ? { ok: true, name, setAside } : saved;
    }
    if (designsEqual(existing, design)) return { ok: true, name, setAside };
  }
  return { ok: false, error: t('errors.saved.full', { max: String(MAX_SAVED_DESIGNS) }) };
}

/** Whether an equal design is saved under any name, and what reading the list set aside (for the caller to say). */
export function isSaved(storage: KeyValueStorage | null, design: Design): { readonly saved: boolean; readonly setAside: readonly string[] } {
  const read = readEntries(storage);
  return read.ok ? { saved: read.entries.some((entry) => designsEqual(entry.design, design)), setAside: read.setAside } : { saved: false, setAside: [] };
}
