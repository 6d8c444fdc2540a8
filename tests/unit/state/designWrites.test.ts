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
  const flushed: string[] = [];
  const idle: (() => void)[] = [];
  const hashWriter: HashWriter = { update: (design) => links.push(design), flush: () => flushed.push('hash') };
  const autosave: Pick<Autosave, 'save' | 'flush'> = {
    save: (design) => (saves.push(design), null),
    flush: () => (flushed.push('autosave'), { ok: true }),
  };
  // A fake clock: timers run, in order, when `advance` passes their time.
  let clock = 0;
  const timers: { at: number; callback: () => void }[] = [];
  const writes = createDesignWrites({
    hashWriter, autosave, whenIdle: (callback) => idle.push(callback), initial: initialState(),
    setTimeout: (callback, ms) => timers.push({ at: clock + ms, callback }), now: () => clock,
  });
  const runIdle = () => idle.splice(0).forEach((callback) => callback());
  const advance = (ms: number) => {
    const end = clock + ms;
    for (;;) {
      timers.sort((a, b) => a.at - b.at);
      if (timers.length === 0 || timers[0]!.at > end) break;
      const timer = timers.shift()!;
      clock = timer.at;
      timer.callback();
    }
    clock = end;
  };
  return { links, saves, flushed, idle, writes, runIdle, advance };
}

const moved = (state: AppState, x: number) => reduce(state, { type: 'movePoint', index: 1, point: [x, 0] });

describe('createDesignWrites(hashWriter, autosave, whenIdle)', () => {
  it('writes the link and the autosave from an idle callback once edits have paused for 400 ms, not during the update', () => {
    const { links, saves, flushed, idle, writes, runIdle, advance } = setup();
    const state = moved(initialState(), 2);
    writes.update(state);
    expect(links).toEqual([]);
    advance(399);
    expect(idle).toHaveLength(0);
    advance(1);
    expect(idle).toHaveLength(1);
    runIdle();
    expect(links).toEqual([state.design]);
    expect(saves).toEqual([state.design]);
    expect(flushed).toEqual(['hash', 'autosave']);
  });

  it('writes a burst of key presses once, 400 ms after the last of them', () => {
    const { links, writes, runIdle, advance, idle } = setup();
    let state = initialState();
    for (let x = 1; x <= 10; x++) {
      state = moved(state, x);
      writes.update(state);
      advance(100);
      runIdle();
    }
    expect(links).toEqual([]);
    advance(299);
    expect(idle).toHaveLength(0);
    advance(1);
    runIdle();
    expect(links).toEqual([state.design]);
  });

  it('writes a burst that never pauses at least every 2 s, each time with the newest state', () => {
    const { links, writes, runIdle, advance } = setup();
    let state = initialState();
    const written: number[] = [];
    for (let x = 1; x <= 50; x++) {
      state = moved(state, x + 10);
      writes.update(state);
      advance(100);
      runIdle();
      if (links.length > written.length) written.push(x);
    }
    // Edits at 0, 100, …, 4900 ms: the first unwritten one at 0 ms is due at 2000 ms, after the 20th edit.
    expect(written).toEqual([20, 40]);
    expect(links.map((d) => d.points[1]![0])).toEqual([30, 50]);
  });

  it('writes nothing while a gesture runs, however long, and the final design once it has ended', () => {
    const { links, saves, idle, writes, runIdle, advance } = setup();
    let state = reduce(initialState(), { type: 'gestureBegin' });
    for (let x = 1; x <= 50; x++) {
      state = moved(state, x);
      writes.update(state);
      advance(100);
    }
    expect(idle).toHaveLength(0);
    state = reduce(state, { type: 'gestureCommit' });
    writes.update(state);
    advance(400);
    runIdle();
    expect(links.map((d) => d.points[1])).toEqual([[50, 0]]);
    expect(saves).toHaveLength(1);
  });

  it('does not write a state whose gesture began after the write was asked for, but writes it when the gesture ends', () => {
    const { links, writes, runIdle, advance } = setup();
    const a = moved(initialState(), 2);
    writes.update(a);
    advance(400);
    const dragging = moved(reduce(a, { type: 'gestureBegin' }), 3);
    writes.update(dragging);
    runIdle();
    expect(links).toEqual([]);
    const done = reduce(dragging, { type: 'gestureCommit' });
    writes.update(done);
    advance(400);
    runIdle();
    expect(links).toEqual([done.design]);
  });

  it('coalesces updates into one write of the newest state, and does not write an unchanged design again', () => {
    const { links, writes, runIdle, advance } = setup();
    const a = moved(initialState(), 2);
    const b = moved(a, 3);
    writes.update(a);
    writes.update(b);
    advance(400);
    runIdle();
    writes.update(reduce(b, { type: 'select', index: 0 }));
    advance(400);
    runIdle();
    expect(links).toHaveLength(1);
    expect(links[0]!.points[1]).toEqual([3, 0]);
    expect(defaultDesign.points[1]).toEqual([1, 0]);
  });

  it('writes nothing for the state the page opened with, nor for actions that leave design and link alone', () => {
    const { links, idle, writes, advance } = setup();
    writes.update(reduce(initialState(), { type: 'select', index: 2 }));
    writes.update(reduce(initialState(), { type: 'setShowLevels', show: true }));
    advance(5000);
    expect(idle).toHaveLength(0);
    expect(links).toHaveLength(0);
  });

  it('flush writes what waits, even mid-gesture, and flushes both writers (pagehide)', () => {
    const { links, flushed, writes } = setup();
    const state = moved(reduce(initialState(), { type: 'gestureBegin' }), 4);
    writes.update(state);
    writes.flush();
    expect(links).toEqual([state.design]);
    expect(flushed).toEqual(['hash', 'autosave', 'hash', 'autosave']);
    expect(writes.flush).not.toThrow();
    expect(links).toHaveLength(1);
  });
});
