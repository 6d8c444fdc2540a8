import { describe, expect, it } from 'vitest';
import type { Autosave } from '../../../src/state/autosave';
import { defaultDesign, initialState } from '../../../src/state/defaults';
import { createDesignWrites } from '../../../src/state/designWrites';
import type { HashWriter } from '../../../src/state/hashWriter';
import { reduce } from '../../../src/state/reducer';
import type { AppState, Design } from '../../../src/state/types';

function setup() {
  const links: Design[] = [];
  const saves: Design[] = [];
  const savedAt: (number | undefined)[] = [];
  let clock = 1000;
  const flushed: string[] = [];
  const idle: (() => void)[] = [];
  const hashWriter: HashWriter = { update: (design) => links.push(design), flush: () => flushed.push('hash') };
  const autosave: Pick<Autosave, 'save' | 'flush'> = {
    save: (design, at) => (saves.push(design), savedAt.push(at), null),
    flush: () => (flushed.push('autosave'), { ok: true }),
  };
  const timers: (() => void)[] = [];
  const writes = createDesignWrites({
    hashWriter, autosave, whenIdle: (callback) => idle.push(callback), initial: initialState(), setTimeout: (callback) => timers.push(callback),
    now: () => clock,
  });
  const runIdle = () => idle.splice(0).forEach((callback) => callback());
  const runTimers = () => timers.splice(0).forEach((callback) => callback());
  const tick = (ms: number) => (clock += ms);
  return { links, saves, savedAt, flushed, idle, writes, runIdle, runTimers, tick };
}

const moved = (state: AppState, x: number) => reduce(state, { type: 'design/movePoint', index: 1, point: [x, 0] });

describe('createDesignWrites(hashWriter, autosave, whenIdle)', () => {
  it('writes the link and the autosave from an idle callback, not during the update', () => {
    const { links, saves, flushed, idle, writes, runIdle } = setup();
    const state = moved(initialState(), 2);
    writes.update(state);
    expect(links).toEqual([]);
    expect(idle).toHaveLength(1);
    runIdle();
    expect(links).toEqual([state.design]);
    expect(saves).toEqual([state.design]);
    expect(flushed).toEqual(['hash', 'autosave']);
  });

  it('dates the autosave by the edit, not by the idle callback that writes it later (another tab may edit in between)', () => {
    const { savedAt, writes, runIdle, runTimers, tick } = setup();
    const a = moved(initialState(), 2);
    writes.update(a);
    tick(5000);
    runIdle();
    expect(savedAt).toEqual([1000]);
    // Edits waiting together are dated by the last of them; a state with the same design keeps its date.
    const b = moved(a, 3);
    writes.update(b);
    tick(100);
    const c = moved(b, 4);
    writes.update(c);
    tick(100);
    writes.update({ ...c, view: { ...c.view } });
    tick(3000);
    runTimers();
    runIdle();
    expect(savedAt).toEqual([1000, 6100]);
  });

  it('writes at most once per interval: edits in between are written together, after it', () => {
    const { links, writes, runIdle, runTimers, idle } = setup();
    const a = moved(initialState(), 2);
    writes.update(a);
    runIdle();
    const b = moved(a, 3);
    const c = moved(b, 4);
    writes.update(b);
    writes.update(c);
    expect(idle).toHaveLength(0);
    runTimers();
    runIdle();
    expect(links).toEqual([a.design, c.design]);
  });

  it('writes nothing while a gesture runs, and the final design once it has ended', () => {
    const { links, saves, idle, writes, runIdle } = setup();
    let state = reduce(initialState(), { type: 'history/gestureBegin' });
    for (let x = 1; x <= 5; x++) {
      state = moved(state, x);
      writes.update(state);
    }
    expect(idle).toHaveLength(0);
    state = reduce(state, { type: 'history/gestureCommit' });
    writes.update(state);
    runIdle();
    expect(links.map((d) => d.points[1])).toEqual([[5, 0]]);
    expect(saves).toHaveLength(1);
  });

  it('does not write a state whose gesture began after the write was asked for, but writes it once the gesture ends', () => {
    const { links, writes, runIdle } = setup();
    const a = moved(initialState(), 2);
    writes.update(a);
    const dragging = moved(reduce(a, { type: 'history/gestureBegin' }), 3);
    writes.update(dragging);
    runIdle();
    expect(links).toEqual([]);
    const done = reduce(dragging, { type: 'history/gestureCommit' });
    writes.update(done);
    runIdle();
    expect(links).toEqual([done.design]);
  });

  it('coalesces updates into one write of the newest state, and does not write an unchanged design again', () => {
    const { links, writes, runIdle } = setup();
    const a = moved(initialState(), 2);
    const b = moved(a, 3);
    writes.update(a);
    writes.update(b);
    runIdle();
    writes.update(reduce(b, { type: 'selection/select', index: 0 }));
    runIdle();
    expect(links).toHaveLength(1);
    expect(links[0]!.points[1]).toEqual([3, 0]);
    expect(defaultDesign.points[1]).toEqual([1, 0]);
  });

  it('writes nothing for the state the page opened with, nor for actions that leave design and link alone', () => {
    const { links, idle, writes } = setup();
    writes.update(reduce(initialState(), { type: 'selection/select', index: 2 }));
    writes.update(reduce(initialState(), { type: 'view/setShowLevels', show: true }));
    expect(idle).toHaveLength(0);
    expect(links).toHaveLength(0);
  });

  it('flush writes what waits, even mid-gesture, and flushes both writers (pagehide)', () => {
    const { links, flushed, writes } = setup();
    const state = moved(reduce(initialState(), { type: 'history/gestureBegin' }), 4);
    writes.update(state);
    writes.flush();
    expect(links).toEqual([state.design]);
    expect(flushed).toEqual(['hash', 'autosave', 'hash', 'autosave']);
  });
});
