import { describe, expect, it } from 'vitest';
import { limitPoints } from '../../../src/core/index';
import { makeMask } from '../../../src/schemes/index';
import { createBufferPool } from '../../../src/worker/bufferPool';
import { createComputeActor } from '../../../src/worker/actor';
import type { WorkerResponse } from '../../../src/worker/protocol';
import { frameRequest } from './fixtures';

describe('createBufferPool', () => {
  it('take(length) gives exactly `length` entries, on a buffer given back when it is at most twice the size', () => {
    const pool = createBufferPool();
    const buffer = new ArrayBuffer(8 * 100);
    pool.give(buffer);
    const reused = pool.take(60);
    expect(reused.length).toBe(60);
    expect(reused.buffer).toBe(buffer);
    pool.give(buffer);
    expect(pool.take(40).buffer).not.toBe(buffer);
  });

  it('never holds more than maxBuffers buffers, nor the same buffer twice', () => {
    const pool = createBufferPool(3);
    const shared = new ArrayBuffer(64);
    pool.give(shared);
    pool.give(shared);
    expect(pool.size).toBe(1);
    for (let i = 0; i < 4; i++) pool.give(new ArrayBuffer(64));
    expect(pool.size).toBe(3);
  });
});

describe('recycled buffers in the compute actor', () => {
  it('a frame computed into handed-back buffers equals limitPoints and reuses their memory', () => {
    const posts: WorkerResponse[] = [];
    const tasks: (() => void)[] = [];
    const handle = createComputeActor((response) => posts.push(response), (task) => tasks.push(task));
    const run = () => {
      while (tasks.length > 0) tasks.shift()!();
    };
    const points = new Float64Array([0, 0, 3, 0, 3, 2, 1, 3, 0, 2]);
    handle(frameRequest(1, { points, level: 4, levels: 2 }));
    run();
    const first = posts[0]!;
    if (first.type !== 'frame') throw new Error(first.error);
    const buffers = [first.curve.buffer, ...first.levels.map((level) => level.buffer)] as ArrayBuffer[];
    // Stale contents: the worker must overwrite every entry.
    for (const buffer of buffers) new Float64Array(buffer).fill(Number.NaN);
    handle({ type: 'recycle', buffers });
    handle(frameRequest(2, { points, level: 4, levels: 2 }));
    run();
    const second = posts[1]!;
    if (second.type !== 'frame') throw new Error(second.error);
    const expected = limitPoints(points, makeMask({ family: 'bspline', N: 2, M: 2 }), 4, { closed: true });
    expect(Array.from(second.curve)).toEqual(Array.from(expected));
    expect(buffers).toContain(second.curve.buffer);
  });
});
