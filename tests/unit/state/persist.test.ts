import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { defaultDesign } from '../../../src/state/defaults';
import { formatLink } from '../../../src/state/link/link';
import { AUTOSAVE_KEY, createAutosave, deleteDesign, DESIGNS_KEY, listDamaged, listDesigns, openDesign, renameDesign, saveDesign, startupDesign } from '../../../src/state/persist';
import type { Design } from '../../../src/state/types';
import { memoryStorage, storageError } from './arbitraries';

const moved: Design = { ...defaultDesign, points: [[0.25, 0.25], ...defaultDesign.points.slice(1)] };
const linked: Design = { ...defaultDesign, scheme: { family: 'bspline', N: 3, M: 2 }, level: 4 };

function throwingStorage(on: 'read' | 'write', name: string): Storage {
  const storage = memoryStorage();
  if (on === 'read') storage.getItem = () => { throw storageError(name); };
  else storage.setItem = () => { throw storageError(name); };
  return storage;
}

beforeEach(() => vi.useFakeTimers());
afterEach(() => vi.useRealTimers());

describe('createAutosave', () => {
  it('writes the newest design once, delayMs after the first unsaved change', () => {
    const storage = memoryStorage();
    const autosave = createAutosave(storage, { delayMs: 400 });
    autosave.save(defaultDesign);
    vi.advanceTimersByTime(200);
    autosave.save(moved);
    expect(storage.data.has(AUTOSAVE_KEY)).toBe(false);
    vi.advanceTimersByTime(200);
    expect(JSON.parse(storage.data.get(AUTOSAVE_KEY)!)).toMatchObject({ format: 'ripplet/1', design: JSON.parse(JSON.stringify(moved)) });
    expect(autosave.load()).toEqual({ ok: true, design: moved });
  });

  it('tells onFault of a write that fails from the timer, once, without waiting for another save', () => {
    const faults: string[] = [];
    const autosave = createAutosave(throwingStorage('write', 'QuotaExceededError'), { delayMs: 10, onFault: (f) => faults.push(f.error) });
    autosave.save(defaultDesign);
    expect(faults).toEqual([]);
    vi.advanceTimersByTime(10);
    expect(faults).toHaveLength(1);
    expect(faults[0]).toMatch(/QuotaExceededError/);
    autosave.save(moved);
    vi.advanceTimersByTime(10);
    expect(faults).toHaveLength(1);
  });

  it('writes at once on flush', () => {
    const storage = memoryStorage();
    const autosave = createAutosave(storage, { delayMs: 400 });
    autosave.save(moved);
    expect(autosave.flush()).toEqual({ ok: true });
    expect(storage.data.has(AUTOSAVE_KEY)).toBe(true);
  });

  it('reports a full storage once, as a warning, without throwing', () => {
    const autosave = createAutosave(throwingStorage('write', 'QuotaExceededError'), { delayMs: 10 });
    expect(autosave.save(defaultDesign)).toBeNull();
    vi.advanceTimersByTime(10);
    const warning = autosave.save(moved);
    expect(warning?.ok).toBe(false);
    expect(warning?.error).toMatch(/storage is full \(QuotaExceededError\)/);
    vi.advanceTimersByTime(10);
    expect(autosave.save(defaultDesign)).toBeNull();
    expect(autosave.flush()).toMatchObject({ ok: false, error: expect.stringMatching(/QuotaExceededError/) });
  });

  it('turns a blocked, missing or corrupt storage into a specific warning', () => {
    expect(createAutosave(throwingStorage('read', 'SecurityError'), { delayMs: 1 }).load()).toMatchObject({ ok: false, error: expect.stringMatching(/blocks storage for this page \(SecurityError\)/) });
    expect(createAutosave(null, { delayMs: 1 }).load()).toMatchObject({ ok: false, error: expect.stringMatching(/storage is unavailable/) });
    expect(createAutosave(null, { delayMs: 1 }).flush()).toEqual({ ok: true });
    const corrupt = memoryStorage();
    corrupt.setItem(AUTOSAVE_KEY, '{"format": "ripplet/1", "design": ');
    expect(createAutosave(corrupt, { delayMs: 1 }).load()).toMatchObject({ ok: false, error: expect.stringMatching(/^the autosave is not JSON/) });
    corrupt.setItem(AUTOSAVE_KEY, JSON.stringify({ format: 'ripplet/1', design: { ...defaultDesign, level: 99 } }));
    expect(createAutosave(corrupt, { delayMs: 1 }).load()).toMatchObject({ ok: false, error: expect.stringMatching(/^the autosave is damaged \(design: level must be 'auto'/) });
    expect(createAutosave(memoryStorage(), { delayMs: 1 }).load()).toEqual({ ok: false, error: 'there is no autosaved design' });
  });
});

describe('saved designs', () => {
  it('saves, lists, renames, opens and deletes designs by name', () => {
    const storage = memoryStorage();
    expect(saveDesign(storage, ' first ', moved)).toEqual({ ok: true });
    expect(saveDesign(storage, '__proto__', linked)).toEqual({ ok: true });
    expect(listDesigns(storage)).toEqual({ ok: true, names: ['first', '__proto__'] });
    expect(renameDesign(storage, 'first', '__proto__')).toEqual({ ok: false, error: "a design named '__proto__' already exists" });
    expect(renameDesign(storage, 'first', 'second')).toEqual({ ok: true });
    expect(openDesign(storage, 'second')).toEqual({ ok: true, design: moved });
    expect(openDesign(storage, '__proto__')).toEqual({ ok: true, design: linked });
    expect(deleteDesign(storage, 'second')).toEqual({ ok: true });
    expect(openDesign(storage, 'second')).toEqual({ ok: false, error: "there is no saved design named 'second'" });
    expect(saveDesign(storage, '   ', moved)).toEqual({ ok: false, error: 'a design name must not be empty' });
  });

  it('sets a list that is not JSON aside, raw, and saving works again', () => {
    const storage = memoryStorage();
    storage.setItem(DESIGNS_KEY, '[1,2');
    expect(saveDesign(storage, 'x', moved)).toEqual({ ok: true });
    expect(listDesigns(storage)).toEqual({ ok: true, names: ['x'] });
    expect(listDamaged(storage)).toMatchObject({ ok: true, entries: [{ what: 'the saved designs', raw: '[1,2' }] });
  });

  it('leaves a damaged list as it is when it cannot be set aside, and says so', () => {
    const storage = memoryStorage();
    storage.setItem(DESIGNS_KEY, '[1,2');
    const write = storage.setItem;
    storage.setItem = (key, value) => {
      if (key.startsWith('ripplet/recovery/')) throw storageError('QuotaExceededError');
      write(key, value);
    };
    expect(saveDesign(storage, 'x', moved)).toMatchObject({ ok: false, error: expect.stringMatching(/not JSON.*could not be set aside .*QuotaExceededError.*left as they are/) });
    expect(storage.getItem(DESIGNS_KEY)).toBe('[1,2');
  });

  it('reports storage faults instead of throwing', () => {
    expect(saveDesign(throwingStorage('write', 'QuotaExceededError'), 'x', moved)).toMatchObject({ ok: false, error: expect.stringMatching(/QuotaExceededError/) });
    expect(listDesigns(throwingStorage('read', 'SecurityError'))).toMatchObject({ ok: false, error: expect.stringMatching(/SecurityError/) });
    expect(listDesigns(null)).toMatchObject({ ok: false, error: expect.stringMatching(/unavailable/) });
  });
});

describe('saved design names', () => {
  it('are stored and shown without bidirectional controls, so that no name displays reversed', () => {
    const storage = memoryStorage();
    expect(saveDesign(storage, '\u202Eevil\u202C.json', moved).ok).toBe(true);
    expect(listDesigns(storage)).toEqual({ ok: true, names: ['evil.json'] });
    storage.setItem(DESIGNS_KEY, JSON.stringify({ format: 'ripplet/1', designs: [{ name: 'a\u2067b\u2069', design: JSON.parse(JSON.stringify(moved)) }] }));
    expect(listDesigns(storage)).toEqual({ ok: true, names: ['ab'] });
    expect(saveDesign(storage, '\u200F\u200E', moved)).toEqual({ ok: false, error: 'a design name must not be empty' });
  });
});

describe('startupDesign', () => {
  const withAutosave = (design: Design) => {
    const storage = memoryStorage();
    storage.setItem(AUTOSAVE_KEY, JSON.stringify({ format: 'ripplet/1', design }));
    return storage;
  };

  it('opens a valid link over the autosave, and keeps the autosave as a saved design', () => {
    const storage = withAutosave(moved);
    const startup = startupDesign(formatLink(linked), storage);
    expect(startup.design).toEqual(linked);
    expect(startup.notice).toEqual({ kind: 'info', text: "Opened the shared link; your autosaved design is still in Saved designs → 'Autosave'." });
    expect(openDesign(storage, 'Autosave')).toEqual({ ok: true, design: moved });
    startupDesign(formatLink(linked), storage);
    expect(listDesigns(storage)).toEqual({ ok: true, names: ['Autosave'] });
  });

  it('says nothing when the link holds the autosaved design', () => {
    expect(startupDesign(formatLink(moved), withAutosave(moved))).toEqual({ design: moved, extras: {}, fromLink: true, editedAt: expect.any(Number) });
  });

  it('explains an invalid link and falls back to the autosave, or to the default', () => {
    const startup = startupDesign('#family=foo', withAutosave(moved));
    expect(startup.design).toEqual(moved);
    expect(startup.notice).toEqual({ kind: 'error', text: "The shared link was not opened: unknown family 'foo' (expected bspline, pitolli, gpp, fourpoint or custom). Showing your autosaved design instead." });
    const none = startupDesign('#family=pitolli&h=NaN&N=2&M=3', memoryStorage());
    expect(none.design).toBe(defaultDesign);
    expect(none.notice?.text).toMatch(/h must be a finite number, got 'NaN'.*the default design/);
  });

  it('opens the autosave without a link, and the default when there is none', () => {
    expect(startupDesign('', withAutosave(moved))).toEqual({ design: moved, fromLink: false, editedAt: 0 });
    expect(startupDesign('#', memoryStorage(), 5)).toEqual({ design: defaultDesign, fromLink: false, editedAt: 5 });
  });

  it('says that nothing is saved when storage is blocked, with a share link as without one', () => {
    expect(startupDesign(formatLink(linked), null)).toMatchObject({ design: linked, notice: { kind: 'warning', text: expect.stringMatching(/^Opened the shared link\. Browser storage is unavailable .*not saved/) } });
    expect(startupDesign(formatLink(linked), throwingStorage('read', 'SecurityError')).notice?.text).toMatch(/blocks storage .*SecurityError/);
    expect(startupDesign('#family=foo', null).notice).toMatchObject({ kind: 'error', text: expect.stringMatching(/not opened.*Browser storage is unavailable/) });
  });

  it('takes an autosave dated in the future (a wrong clock) as written now, so that a later edit replaces it', () => {
    const storage = withAutosave(moved);
    const stored = JSON.parse(storage.getItem(AUTOSAVE_KEY)!);
    storage.setItem(AUTOSAVE_KEY, JSON.stringify({ ...stored, tab: 'other', at: 4e12 }));
    expect(startupDesign('', storage, 1000)).toMatchObject({ design: moved, editedAt: 1000 });
    const autosave = createAutosave(storage, { delayMs: 0, tab: 'mine', now: () => 2000 });
    autosave.save(linked);
    autosave.flush();
    expect(JSON.parse(storage.getItem(AUTOSAVE_KEY)!).design).toEqual(JSON.parse(JSON.stringify(linked)));
  });

  it('still opens when storage is null, blocked or corrupt', () => {
    expect(startupDesign(formatLink(linked), null).design).toEqual(linked);
    expect(startupDesign('', null)).toMatchObject({ design: defaultDesign, notice: { kind: 'warning' } });
    expect(startupDesign('', throwingStorage('read', 'SecurityError')).notice?.text).toMatch(/SecurityError/);
    const corrupt = memoryStorage();
    corrupt.setItem(AUTOSAVE_KEY, 'not json');
    expect(startupDesign('', corrupt)).toMatchObject({ design: defaultDesign, notice: { kind: 'warning', text: expect.stringMatching(/not JSON/) } });
  });
});
