import * as v from 'valibot';
import { designsEqual, validateDesign } from './design';
import type { DesignResult, Result } from './result';
import { parseUntrustedJson } from './safeJson';
import { issueText } from './schemas';
import { readItem, writeItem, type KeyValueStorage } from './storage';
import type { Design } from './types';

// The user's named designs, stored together as {format: 'ripplet/1', designs: [{name, design}, …]}.
// A list, not an object keyed by name, so that no name can collide with an object's own properties.

export const DESIGNS_KEY = 'ripplet/designs';
const FORMAT = 'ripplet/1';
const MAX_NAME_LENGTH = 80;
const MAX_SAVED = 100;
const MAX_STORED_LENGTH = 32 * 2 ** 20;

interface Entry {
  readonly name: string;
  readonly design: unknown;
}

type Done = Result;

const listSchema = v.strictObject({
  format: v.literal(FORMAT, `saved designs are not a '${FORMAT}' record`),
  designs: v.array(v.strictObject({ name: v.string('a saved design has no name'), design: v.unknown() }), 'saved designs must be a list'),
});

function readEntries(storage: KeyValueStorage | null): Result<{ readonly entries: readonly Entry[] }> {
  const read = readItem(storage, DESIGNS_KEY);
  if (!read.ok) return read;
  if (read.text === null) return { ok: true, entries: [] };
  const parsed = parseUntrustedJson(read.text, MAX_STORED_LENGTH, 'the saved designs');
  if (!parsed.ok) return { ok: false, error: `${parsed.error}; they were left as they are` };
  const list = v.safeParse(listSchema, parsed.value, { abortEarly: true });
  if (!list.success) return { ok: false, error: `the saved designs are damaged (${issueText(list.issues)}); they were left as they are` };
  return { ok: true, entries: list.output.designs };
}

function writeEntries(storage: KeyValueStorage | null, entries: readonly Entry[]): Done {
  return writeItem(storage, DESIGNS_KEY, JSON.stringify({ format: FORMAT, designs: entries }));
}

function nameError(name: string): string | null {
  const trimmed = name.trim();
  if (trimmed === '') return 'a design name must not be empty';
  if (trimmed.length > MAX_NAME_LENGTH) return `a design name must be at most ${MAX_NAME_LENGTH} characters, got ${trimmed.length}`;
  return null;
}

/** The names of the saved designs, in the order they were first saved. */
export function listDesigns(storage: KeyValueStorage | null): Result<{ readonly names: readonly string[] }> {
  const read = readEntries(storage);
  return read.ok ? { ok: true, names: read.entries.map((entry) => entry.name) } : read;
}

/** Saves a design under a name, replacing a design of the same name. */
export function saveDesign(storage: KeyValueStorage | null, name: string, design: Design): Done {
  const error = nameError(name);
  if (error !== null) return { ok: false, error };
  const read = readEntries(storage);
  if (!read.ok) return read;
  const key = name.trim();
  const exists = read.entries.some((entry) => entry.name === key);
  if (!exists && read.entries.length >= MAX_SAVED) return { ok: false, error: `at most ${MAX_SAVED} designs can be saved; delete one first` };
  const entry = { name: key, design };
  return writeEntries(storage, exists ? read.entries.map((e) => (e.name === key ? entry : e)) : [...read.entries, entry]);
}

/** Gives a saved design a new name that no other saved design has. */
export function renameDesign(storage: KeyValueStorage | null, oldName: string, newName: string): Done {
  const error = nameError(newName);
  if (error !== null) return { ok: false, error };
  const read = readEntries(storage);
  if (!read.ok) return read;
  const key = newName.trim();
  if (!read.entries.some((entry) => entry.name === oldName)) return { ok: false, error: `there is no saved design named '${oldName}'` };
  if (key === oldName) return { ok: true };
  if (read.entries.some((entry) => entry.name === key)) return { ok: false, error: `a design named '${key}' already exists` };
  return writeEntries(storage, read.entries.map((entry) => (entry.name === oldName ? { name: key, design: entry.design } : entry)));
}

/** Removes a saved design. */
export function deleteDesign(storage: KeyValueStorage | null, name: string): Done {
  const read = readEntries(storage);
  if (!read.ok) return read;
  if (!read.entries.some((entry) => entry.name === name)) return { ok: false, error: `there is no saved design named '${name}'` };
  return writeEntries(storage, read.entries.filter((entry) => entry.name !== name));
}

/** The saved design of that name, validated as every loaded design is. */
export function openDesign(storage: KeyValueStorage | null, name: string): DesignResult {
  const read = readEntries(storage);
  if (!read.ok) return read;
  const entry = read.entries.find((e) => e.name === name);
  if (entry === undefined) return { ok: false, error: `there is no saved design named '${name}'` };
  const design = validateDesign(entry.design);
  return design.ok ? design : { ok: false, error: `the saved design '${name}' is damaged: ${design.error}` };
}

/** Saves a copy under `base`, or `base 2`, `base 3`, … unless an equal design is already saved under one of them. */
export function keepCopy(storage: KeyValueStorage | null, base: string, design: Design): Result<{ readonly name: string }> {
  const read = readEntries(storage);
  if (!read.ok) return read;
  const taken = new Set(read.entries.map((entry) => entry.name));
  for (let i = 1; i <= MAX_SAVED + 1; i++) {
    const name = i === 1 ? base : `${base} ${i}`;
    if (!taken.has(name)) {
      const saved = saveDesign(storage, name, design);
      return saved.ok ? { ok: true, name } : saved;
    }
    const existing = validateDesign(read.entries.find((entry) => entry.name === name)!.design);
    if (existing.ok && designsEqual(existing.design, design)) return { ok: true, name };
  }
  return { ok: false, error: `at most ${MAX_SAVED} designs can be saved; delete one first` };
}
