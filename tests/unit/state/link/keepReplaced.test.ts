import { describe, expect, it } from 'vitest';
import { defaultDesign } from '../../../../src/state/defaults';
import { keepReplacedDesign } from '../../../../src/state/link/keepReplaced';
import { DESIGNS_KEY, listDesigns, listSaved, openDesign, saveDesign } from '../../../../src/state/persist';
import type { Design } from '../../../../src/state/types';
import { memoryStorage, storageError } from '../arbitraries';

// The English name a replaced design is kept under (the catalog's change.beforeLink), written out independently of it.
const REPLACED_NAME = 'Before link';
const edited: Design = { ...defaultDesign, points: [[0, 0.4], ...defaultDesign.points.slice(1)] };
const square: Design = { scheme: { family: 'bspline', N: 3, M: 2 }, closed: true, ends: 'free', level: 'auto', points: [[0, 0], [2, 0], [2, 2], [0, 2]] } as Design;

describe('keepReplacedDesign', () => {
  it('keeps an edited design that a link replaces in Saved designs, and says where', () => {
    const storage = memoryStorage();
    const notice = keepReplacedDesign(storage, edited, square);
    expect(notice?.kind).toBe('info');
    expect(notice?.text).toContain(`Saved designs → '${REPLACED_NAME}'`);
    expect(openDesign(storage, REPLACED_NAME)).toEqual({ ok: true, design: edited });
  });

  it('keeps nothing when nothing would be lost: the same design, the default one, or one saved already', () => {
    const storage = memoryStorage();
    expect(keepReplacedDesign(storage, square, square)).toBeNull();
    expect(keepReplacedDesign(storage, defaultDesign, square)).toBeNull();
    expect(saveDesign(storage, 'Mine', edited).ok).toBe(true);
    expect(keepReplacedDesign(storage, edited, square)).toBeNull();
    expect(listDesigns(storage)).toEqual({ ok: true, names: ['Mine'] });
  });

  // The read that sets a damaged entry aside is the only one that finds it: whatever it returns is all the user hears.
  it('says what reading the saved list set aside, whether or not it keeps a copy', () => {
    const damaged = { name: 'Broken', design: { ...square, points: [[0, 0], ['x', 1]] } };
    for (const [current, saved] of [[edited, []], [edited, [{ name: 'Mine', design: edited }]]] as const) {
      const storage = memoryStorage();
      storage.setItem(DESIGNS_KEY, JSON.stringify({ format: 'ripplet/1', designs: [...saved, damaged] }));
      const notice = keepReplacedDesign(storage, current, square);
      expect(notice?.kind).toBe('warning');
      expect(notice?.text).toContain("'Broken'");
      expect(notice?.text).toContain('Damaged');
      expect(listSaved(storage)).toMatchObject({ ok: true, setAside: [] });
    }
  });

  it('a second replaced design gets a name of its own', () => {
    const storage = memoryStorage();
    keepReplacedDesign(storage, edited, square);
    const other: Design = { ...edited, points: [[0, 0.7], ...edited.points.slice(1)] };
    expect(keepReplacedDesign(storage, other, square)?.text).toContain(`'${REPLACED_NAME} 2'`);
  });

  it('warns, naming the fault, when storage refuses the copy', () => {
    const storage = memoryStorage();
    storage.setItem = () => {
      throw storageError('QuotaExceededError');
    };
    const notice = keepReplacedDesign(storage, edited, square);
    expect(notice?.kind).toBe('warning');
    expect(notice?.text).toMatch(/could not be kept.*full.*Undo brings it back/);
  });
});
