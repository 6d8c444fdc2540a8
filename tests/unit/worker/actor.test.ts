import { afterEach, describe, expect, it, vi } from 'vitest';
import { limitPoints } from '../../../src/core/index';
import { makeMask } from '../../../src/schemes/index';
import { createComputeActor } from '../../../src/worker/actor';
import type { FrameRequest, WorkerResponse } from '../../../src/worker/protocol';
import { float64Arrays, frameRequest } from './fixtures';

function setup() {
  const tasks: (() => void)[] = [];
  const posts: { response: WorkerResponse; transfer: ArrayBuffer[] }[] = [];
  const handle = createComputeActor(
    (response, transfer) => posts.push({ response, transfer }),
    (task) => tasks.push(task),
  );
  const flush = () => {
    while (tasks.length > 0) tasks.shift()!();
  };
  return { handle, posts, flush };
}

afterEach(() => {
  vi.useRealTimers();
});

describe('createComputeActor', () => {
  it('computes only the newest of a burst of queued frame requests', () => {
    const { handle, posts, flush } = setup();
    for (let id = 1; id <= 4; id++) handle(frameRequest(id, { points: new Float64Array([id, 0, 1, 0, 1, 1, 0, 1]) }));
    flush();
    expect(posts.map((p) => p.response.id)).toEqual([4]);
    const response = posts[0]!.response;
    if (response.type !== 'frame') throw new Error(response.error);
    const expected = limitPoints(new Float64Array([4, 0, 1, 0, 1, 1, 0, 1]), makeMask({ family: 'bspline', N: 2, M: 2 }), 2, { closed: true });
    expect(Array.from(response.curve)).toEqual(Array.from(expected));
  });

  it('posts every Float64Array buffer of a frame in the transfer list, each once', () => {
    const { handle, posts, flush } = setup();
    handle(frameRequest(1, { levels: 2 }));
    flush();
    const { response, transfer } = posts[0]!;
    const buffers = float64Arrays(response).map((array) => array.buffer);
    expect(buffers.length).toBe(7);
    expect(new Set(transfer)).toEqual(new Set(buffers));
    expect(transfer.length).toBe(new Set(transfer).size);
    const received = structuredClone(response, { transfer });
    expect(float64Arrays(response).every((array) => array.length === 0)).toBe(true);
    expect(float64Arrays(received).every((array) => array.length > 0)).toBe(true);
  });

  it('a drag after a transferred frame still gets the scheme data right', () => {
    const { handle, posts, flush } = setup();
    handle(frameRequest(1));
    flush();
    structuredClone(posts[0]!.response, { transfer: posts[0]!.transfer });
    handle(frameRequest(2));
    flush();
    const response = posts[1]!.response;
    if (response.type !== 'frame') throw new Error(response.error);
    expect(Array.from(response.mask)).toEqual([0.25, 0.75, 0.75, 0.25]);
  });

  it("'cancel' drops a waiting request with that id", () => {
    const { handle, posts, flush } = setup();
    handle(frameRequest(5));
    handle({ type: 'cancel', id: 5 });
    flush();
    expect(posts).toEqual([]);
  });

  it('turns a core RangeError into an ErrorResult with an empty transfer list', () => {
    const { handle, posts, flush } = setup();
    handle(frameRequest(6, { level: -1 }));
    flush();
    expect(posts).toEqual([{ response: { type: 'error', id: 6, error: 'level must be an integer ≥ 0, got -1.' }, transfer: [] }]);
  });

  it('turns any other exception into an ErrorResult instead of letting it escape', () => {
    const { handle, posts, flush } = setup();
    const request = { ...frameRequest(7) };
    Object.defineProperty(request, 'scheme', { get: () => { throw new TypeError('boom'); } });
    handle(request as unknown as FrameRequest);
    expect(flush).not.toThrow();
    expect(posts[0]!.response).toMatchObject({ type: 'error', id: 7 });
    expect((posts[0]!.response as { error: string }).error).toMatch(/^The computation failed: /);
  });

  it("'crash' (the test hook) throws an uncaught error from a later task", () => {
    vi.useFakeTimers();
    const { handle, posts } = setup();
    expect(() => handle({ type: 'crash' })).not.toThrow();
    expect(() => vi.runAllTimers()).toThrow('Crash requested (test hook).');
    expect(posts).toEqual([]);
  });
});
