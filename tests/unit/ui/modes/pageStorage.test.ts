import { describe, expect, it } from 'vitest';
import { memoryStorage, pageStorage } from '../../../../src/ui/modes/pageStorage';

/** A stand-in for a window: top-level or framed, with or without a readable localStorage. */
function fakeWindow(framed: boolean, storage: 'ok' | 'throws'): Window {
  const local = memoryStorage();
  const win = {
    get localStorage() {
      if (storage === 'throws') throw new DOMException('Access is denied for this document.', 'SecurityError');
      return local;
    },
  } as unknown as { self: unknown; top: unknown; localStorage: unknown };
  win.self = win;
  win.top = framed ? {} : win;
  return win as unknown as Window;
}

describe('memoryStorage', () => {
  it('reads back what was written, forgets what was removed, and returns null for a missing key', () => {
    const storage = memoryStorage();
    expect(storage.getItem('a')).toBeNull();
    storage.setItem('a', 'one');
    expect(storage.getItem('a')).toBe('one');
    storage.removeItem('a');
    expect(storage.getItem('a')).toBeNull();
  });
});

describe('pageStorage', () => {
  it("is the browser's storage for a page that may use it", () => {
    const win = fakeWindow(false, 'ok');
    expect(pageStorage(win, false)).toBe(win.localStorage);
    expect(pageStorage(fakeWindow(true, 'ok'), false)).not.toBeNull();
  });

  it('is null (so the user is warned) for a top-level page the browser refuses storage', () => {
    expect(pageStorage(fakeWindow(false, 'throws'), false)).toBeNull();
  });

  it.each([
    ['a framed page refused storage', fakeWindow(true, 'throws'), false],
    ['an embed that could store', fakeWindow(false, 'ok'), true],
    ['an embed refused storage', fakeWindow(true, 'throws'), true],
  ] as const)('keeps work in memory, warning no one, in %s', (_, win, embed) => {
    const storage = pageStorage(win, embed);
    expect(storage).not.toBeNull();
    storage!.setItem('k', 'v');
    expect(storage!.getItem('k')).toBe('v');
  });

  it("never writes an embed's work into the browser's storage", () => {
    const win = fakeWindow(false, 'ok');
    pageStorage(win, true)!.setItem('only-in-memory', '1');
    expect(win.localStorage.getItem('only-in-memory')).toBeNull();
  });
});
