import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { defaultDesign } from '../../../src/state/defaults';
import { AUTOSAVE_KEY, deleteDamaged, DESIGNS_KEY, listDamaged, listSaved, openDesign, saveDesign, startupDesign } from '../../../src/state/persist';
import type { Design } from '../../../src/state/types';
import { memoryStorage } from './arbitraries';

const square: Design = { ...defaultDesign, scheme: { family: 'bspline', N: 2, M: 2 }, points: [[0, 0], [1, 0], [1, 1], [0, 1]] };
const good = (name: string, design: Design = square) => ({ name, design: JSON.parse(JSON.stringify(design)) as unknown });

/** The corrupt entries a careless hand or a broken extension leaves in a list of saved designs. */
const DAMAGED_ENTRIES: readonly unknown[] = [
  null, 1, 'text', [], {}, { name: 'only a name' }, { design: good('x').design }, { name: 7, design: good('x').design },
  { name: '', design: good('x').design }, { name: 'x'.repeat(81), design: good('x').design }, { name: 'extra', design: good('x').design, more: 1 },
  { name: 'one point', design: { ...good('x').design as object, points: [[0, 0]] } },
  { name: 'NaN', design: { ...good('x').design as object, points: [[0, 0], [null, 1]] } },
  { name: 'far', design: { ...good('x').design as object, points: [[0, 0], [1e7, 1]] } },
  { name: 'N = 99', design: { ...good('x').design as object, scheme: { family: 'bspline', N: 99, M: 2 } } },
  { name: 'family', design: { ...good('x').design as object, scheme: { family: 'nurbs' } } },
  { name: 'level', design: { ...good('x').design as object, level: -1 } },
  { name: 'First', design: good('x').design },
];

const store = (designs: readonly unknown[]) => {
  const storage = memoryStorage();
  storage.setItem(DESIGNS_KEY, JSON.stringify({ format: 'ripplet/1', designs }));
  return storage;
};

describe('saved designs heal', () => {
  for (const [index, damaged] of DAMAGED_ENTRIES.entries()) {
    it(`a damaged entry (${index + 1}: ${JSON.stringify(damaged)?.slice(0, 50)}) is set aside, raw, and the others keep working`, () => {
      const storage = store([good('First'), damaged, good('Last')]);
      const listed = listSaved(storage);
      expect(listed.ok && listed.entries.map((e) => e.name)).toEqual(['First', 'Last']);
      expect(listed.ok && listed.setAside).toEqual([expect.stringMatching(/is damaged \(.+\); it was set aside under Damaged$/)]);
      expect(listed.ok && listed.setAside[0]).not.toMatch(/Invalid|Expected|\.\./);
      const damagedList = listDamaged(storage);
      expect(damagedList.ok && damagedList.entries.map((e) => JSON.parse(e.raw) as unknown)).toEqual([damaged]);
      expect(saveDesign(storage, 'New', defaultDesign)).toEqual({ ok: true });
      expect(openDesign(storage, 'Last')).toEqual({ ok: true, design: square });
      expect(openDesign(storage, 'New')).toEqual({ ok: true, design: defaultDesign });
    });
  }

  it('sets a whole damaged value aside and starts a new list, for any JSON that is not a list of designs (property)', () => {
    fc.assert(
      fc.property(fc.jsonValue().filter((value) => !(typeof value === 'object' && value !== null && !Array.isArray(value) && (value as Record<string, unknown>).format === 'ripplet/1')), (value) => {
        const storage = memoryStorage();
        const raw = JSON.stringify(value);
        storage.setItem(DESIGNS_KEY, raw);
        expect(saveDesign(storage, 'Kept', square)).toEqual({ ok: true });
        expect(openDesign(storage, 'Kept')).toEqual({ ok: true, design: square });
        const damaged = listDamaged(storage);
        expect(damaged.ok && damaged.entries.map((e) => e.raw)).toEqual([raw]);
      }),
      { numRuns: 200 },
    );
  });

  it('lists a value set aside with what it was, and deletes it', () => {
    const storage = store([good('First'), { name: 'one point', design: { ...square, points: [[0, 0]] } }]);
    listSaved(storage);
    const damaged = listDamaged(storage);
    if (!damaged.ok) throw new Error(damaged.error);
    expect(damaged.entries).toHaveLength(1);
    expect(damaged.entries[0]!.what).toBe("the saved design 'one point'");
    expect(deleteDamaged(storage, damaged.entries[0]!.key)).toEqual({ ok: true });
    expect(listDamaged(storage)).toEqual({ ok: true, entries: [] });
    expect(deleteDamaged(storage, DESIGNS_KEY)).toMatchObject({ ok: false });
  });
});

describe('a damaged autosave', () => {
  it('is set aside at start, never overwritten, and the app says so', () => {
    const storage = memoryStorage();
    const raw = JSON.stringify({ format: 'ripplet/1', design: { ...square, points: [[0, 0]] } });
    storage.setItem(AUTOSAVE_KEY, raw);
    const startup = startupDesign('', storage, 1234);
    expect(startup.design).toBe(defaultDesign);
    expect(startup.notice).toEqual({
      kind: 'warning',
      text: 'The autosave is damaged (design: points: a closed curve needs at least 2 control points (at most 5000), got 1); it was set aside under Saved designs → Damaged.',
    });
    expect(storage.getItem(AUTOSAVE_KEY)).toBeNull();
    const damaged = listDamaged(storage);
    expect(damaged.ok && damaged.entries).toEqual([{ key: expect.stringMatching(/^ripplet\/recovery\/0+1234\//), what: 'the autosave', at: 1234, raw }]);
  });

  it('is set aside, not replaced, when a link opens over it', () => {
    const storage = memoryStorage();
    storage.setItem(AUTOSAVE_KEY, '{"format": "ripplet/1", "design": ');
    const startup = startupDesign('#family=bspline&N=2&M=2&pts=0,0;1,0;1,1', storage, 1);
    expect(startup.design.scheme).toEqual({ family: 'bspline', N: 2, M: 2 });
    expect(startup.notice?.text).toMatch(/^Opened the shared link \(the autosave is not JSON.*; it was set aside under Saved designs → Damaged\)\.$/);
    const damaged = listDamaged(storage);
    expect(damaged.ok && damaged.entries.map((e) => e.raw)).toEqual(['{"format": "ripplet/1", "design": ']);
  });
});
