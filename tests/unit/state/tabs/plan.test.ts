import fc from 'fast-check';
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { defaultDesign } from '../../../../src/state/defaults';
import { designsEqual } from '../../../../src/state/design';
import { AUTOSAVE_KEY, createAutosave, OFFER_MS, planTabs, readTabEntries, type TabEntry } from '../../../../src/state/persist';
import { readRecord } from '../../../../src/state/storedRecord';
import type { Design } from '../../../../src/state/types';
import { memoryStorage } from '../arbitraries';

const at = (x: number): Design => ({ ...defaultDesign, points: [[x, 0], ...defaultDesign.points.slice(1)] });
const shared = (storage: Storage): Design | null => {
  const text = storage.getItem(AUTOSAVE_KEY);
  if (text === null) return null;
  const read = readRecord(text, 'the autosave');
  return read.ok ? read.record.design : null;
};
const own = (storage: Storage, tab: string): Design | null => {
  const text = storage.getItem(`ripplet/tab/${tab}`);
  const read = text === null ? null : readRecord(text, 'a tab');
  return read?.ok ? read.record.design : null;
};

describe('createAutosave across tabs', () => {
  beforeEach(() => vi.useFakeTimers());
  afterEach(() => vi.useRealTimers());

  it('keeps each tab’s design under its own key, and the newest edit as the shared last design', () => {
    const storage = memoryStorage();
    let clock = 1000;
    const a = createAutosave(storage, { delayMs: 400, tab: 'A', now: () => clock });
    const b = createAutosave(storage, { delayMs: 400, tab: 'B', now: () => clock });
    a.save(at(1));
    a.flush();
    clock += 10;
    b.save(at(2));
    b.flush();
    expect(own(storage, 'A')).toEqual(at(1));
    expect(own(storage, 'B')).toEqual(at(2));
    expect(shared(storage)).toEqual(at(2));
  });

  it('does not let a tab closed just after an old edit put that edit over a newer one from another tab', () => {
    const storage = memoryStorage();
    let clock = 1000;
    const a = createAutosave(storage, { delayMs: 400, tab: 'A', now: () => clock });
    const b = createAutosave(storage, { delayMs: 400, tab: 'B', now: () => clock });
    a.save(at(1)); // edited at 1000, still waiting for its timer
    clock += 100;
    b.save(at(2));
    b.flush(); // B's edit at 1100 is the newest
    clock += 100;
    a.close(); // pagehide flushes A's older edit
    expect(shared(storage)).toEqual(at(2));
    expect(own(storage, 'A')).toEqual(at(1));
    expect(JSON.parse(storage.getItem('ripplet/tab/A')!).closed).toBe(true);
  });

  it('tries a failed write again, so that the design is saved once storage works again without another edit', () => {
    const storage = memoryStorage();
    const write = storage.setItem;
    let full = true;
    storage.setItem = (key, value) => {
      if (full) throw Object.assign(new Error('full'), { name: 'QuotaExceededError' });
      write(key, value);
    };
    const faults: string[] = [];
    const a = createAutosave(storage, { delayMs: 400, retryMs: 2000, tab: 'A', now: () => 1, onFault: (f) => faults.push(f.error) });
    a.save(at(7));
    vi.advanceTimersByTime(400);
    expect(own(storage, 'A')).toBeNull();
    expect(faults).toEqual(['browser storage is full (QuotaExceededError) while autosaving; delete saved designs or export your design as JSON']);
    full = false;
    vi.advanceTimersByTime(2000);
    expect(own(storage, 'A')).toEqual(at(7));
    expect(shared(storage)).toEqual(at(7));
    expect(faults).toHaveLength(1);
  });

  it('holds, after any interleaving of edits and writes, each tab’s last edit in its key and the newest in the shared one (property)', () => {
    const step = fc.record({ tab: fc.integer({ min: 0, max: 2 }), kind: fc.constantFrom('edit', 'flush', 'close', 'wait') });
    fc.assert(
      fc.property(fc.array(step, { minLength: 1, maxLength: 40 }), (steps) => {
        const storage = memoryStorage();
        let clock = 0;
        const tabs = ['A', 'B', 'C'].map((tab) => createAutosave(storage, { delayMs: 400, tab, now: () => clock }));
        const last = new Map<number, { design: Design; at: number }>();
        let x = 0;
        for (const { tab, kind } of steps) {
          clock += 7;
          if (kind === 'edit') {
            const design = at(++x);
            tabs[tab]!.save(design);
            last.set(tab, { design, at: clock });
          } else if (kind === 'flush') tabs[tab]!.flush();
          else if (kind === 'close') tabs[tab]!.close();
          else vi.advanceTimersByTime(400);
        }
        tabs.forEach((t) => t.close());
        for (const [tab, { design }] of last) expect(own(storage, ['A', 'B', 'C'][tab]!)).toEqual(design);
        const newest = [...last.values()].sort((p, q) => q.at - p.at)[0];
        expect(shared(storage)).toEqual(newest?.design ?? null);
      }),
      { numRuns: 200 },
    );
  });
});

const entry = (tab: string, design: Design, recordAt: number, closed = true): TabEntry => ({ key: `ripplet/tab/${tab}`, record: { tab, design, at: recordAt, closed } });

describe('planTabs', () => {
  const now = 10 * OFFER_MS;

  it('offers a gone tab’s different design from the last hour, and keeps an older one without offering it', () => {
    const plan = planTabs([entry('A', at(1), now - 1000), entry('B', at(2), now - 2 * OFFER_MS)], { self: 'C', live: new Set(['C']), opened: at(3), saved: [], now });
    expect(plan.keep.map((e) => e.record.tab)).toEqual(['A', 'B']);
    expect(plan.offer.map((e) => e.record.tab)).toEqual(['A']);
    expect(plan.remove).toEqual([]);
  });

  it('removes a gone tab’s design that this tab opened or that is saved; never touches an open tab', () => {
    const plan = planTabs(
      [entry('A', at(1), now), entry('B', at(2), now), entry('D', at(4), now, false)],
      { self: 'C', live: new Set(['C', 'D']), opened: at(1), saved: [at(2)], now },
    );
    expect(plan.remove.map((e) => e.record.tab).sort()).toEqual(['A', 'B']);
    expect(plan.keep).toEqual([]);
  });

  it('reads a record’s closed flag when the browser cannot list the open tabs', () => {
    const plan = planTabs([entry('A', at(1), now, false), entry('B', at(2), now, true)], { self: 'C', live: null, opened: at(3), saved: [], now });
    expect(plan.keep.map((e) => e.record.tab)).toEqual(['B']);
  });

  it('loses no gone tab’s design: each is kept once or lives on elsewhere, and no open tab is touched (property)', () => {
    const design = fc.integer({ min: 0, max: 5 }).map(at);
    const entries = fc.uniqueArray(
      fc.record({ tab: fc.constantFrom('A', 'B', 'C', 'D', 'E', 'F'), design, at: fc.integer({ min: 0, max: now }), closed: fc.boolean() }),
      { selector: (e) => e.tab, maxLength: 6 },
    );
    fc.assert(
      fc.property(entries, fc.subarray(['A', 'B', 'C', 'D', 'E', 'F']), design, fc.array(design, { maxLength: 3 }), (list, live, opened, saved) => {
        const all = list.map((e) => entry(e.tab, e.design, e.at, e.closed));
        const plan = planTabs(all, { self: 'A', live: new Set(['A', ...live]), opened, saved, now });
        const gone = all.filter((e) => e.record.tab !== 'A' && !live.includes(e.record.tab));
        expect([...plan.remove, ...plan.keep].sort((p, q) => (p.key < q.key ? -1 : 1))).toEqual([...gone].sort((p, q) => (p.key < q.key ? -1 : 1)));
        const elsewhere = [opened, ...saved, ...plan.keep.map((e) => e.record.design)];
        for (const e of plan.remove) expect(elsewhere.some((d) => designsEqual(d, e.record.design))).toBe(true);
        plan.keep.forEach((e, i) => {
          expect([opened, ...saved, ...plan.keep.slice(0, i).map((k) => k.record.design)].some((d) => designsEqual(d, e.record.design))).toBe(false);
        });
        expect(plan.offer).toEqual(plan.keep.filter((e) => now - e.record.at <= OFFER_MS));
      }),
      { numRuns: 300 },
    );
  });
});

describe('readTabEntries', () => {
  it('sets a damaged tab record aside and reads the others', () => {
    const storage = memoryStorage();
    const a = createAutosave(storage, { delayMs: 1, tab: 'A', now: () => 5 });
    a.save(at(1));
    a.close();
    storage.setItem('ripplet/tab/B', '{"format": "ripplet/1", "design": {"points": [[0, 0]]}}');
    const read = readTabEntries(storage, 7);
    expect(read.ok && read.entries.map((e) => [e.record.tab, e.record.at, e.record.closed])).toEqual([['A', 5, true]]);
    expect(read.ok && read.setAside).toEqual([expect.stringMatching(/^another tab's autosave is damaged \(design: scheme is missing\); it was set aside under Damaged$/)]);
    expect(storage.getItem('ripplet/tab/B')).toBeNull();
    expect([...storage.data.keys()].filter((key) => key.startsWith('ripplet/recovery/'))).toHaveLength(1);
  });
});
