import fc from 'fast-check';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { createComputeClient, type FrameParams, type WorkerLike } from '../../../src/worker/client';
import type { FrameRequest, FrameResult, WorkerRequest, WorkerResponse } from '../../../src/worker/protocol';
import { frameRequest, frameResult } from './fixtures';
import { MAX_RESTARTS } from '../../../src/core/budgets';

class FakeWorker implements WorkerLike {
  readonly posted: { message: WorkerRequest; transfer: Transferable[] }[] = [];
  terminated = false;
  onmessage: ((event: MessageEvent<WorkerResponse>) => void) | null = null;
  onerror: ((event: ErrorEvent) => void) | null = null;
  onmessageerror: ((event: MessageEvent) => void) | null = null;

  postMessage(message: WorkerRequest, transfer: Transferable[]): void {
    this.posted.push({ message, transfer });
  }
  terminate(): void {
    this.terminated = true;
  }
  reply(response: WorkerResponse): void {
    this.onmessage?.({ data: response } as MessageEvent<WorkerResponse>);
  }
  raise(): void {
    this.onerror?.({ message: 'boom', preventDefault() {} } as unknown as ErrorEvent);
  }
  frames(): FrameRequest[] {
    return this.posted.flatMap(({ message }) => (message.type === 'frame' ? [message] : []));
  }
}

function setup(timeoutMs?: number) {
  const workers: FakeWorker[] = [];
  const frames: FrameResult[] = [];
  const errors: { message: string; restarted: boolean }[] = [];
  const client = createComputeClient({
    spawn: () => {
      const worker = new FakeWorker();
      workers.push(worker);
      return worker;
    },
    onFrame: (result) => frames.push(result),
    onError: (message, { restarted }) => errors.push({ message, restarted }),
    ...(timeoutMs === undefined ? {} : { timeoutMs }),
  });
  return { client, workers, frames, errors, current: () => workers[workers.length - 1]! };
}

function params(x = 0): FrameParams {
  const { type: _type, id: _id, ...rest } = frameRequest(0, { points: new Float64Array([x, 0, 1, 0, 1, 1, 0, 1]) });
  return rest;
}

afterEach(() => {
  vi.useRealTimers();
});

describe('createComputeClient', () => {
  it('sends a request at once with its points buffer in the transfer list', () => {
    const { client, current } = setup();
    const id = client.request(params(0.5));
    const [sent] = current().posted;
    expect(sent!.message).toMatchObject({ type: 'frame', id, closed: true, level: 2 });
    const message = sent!.message as FrameRequest;
    expect(Array.from(message.points)).toEqual([0.5, 0, 1, 0, 1, 1, 0, 1]);
    expect(sent!.transfer).toEqual([message.points.buffer]);
  });

  it("leaves the caller's points array usable", () => {
    const { client } = setup();
    const request = params(2);
    client.request(request);
    expect(request.points.length).toBe(8);
    expect(request.points[0]).toBe(2);
  });

  it('keeps one request in flight: a request made meanwhile replaces the waiting one, which is never sent', () => {
    const { client, current, frames } = setup();
    const first = client.request(params(1));
    client.request(params(2));
    const third = client.request(params(3));
    expect(current().frames().map((m) => m.id)).toEqual([first]);
    current().reply(frameResult(first));
    expect(current().frames().map((m) => m.id)).toEqual([first, third]);
    expect(current().frames()[1]!.points[0]).toBe(3);
    current().reply(frameResult(third));
    expect(frames.map((f) => f.id)).toEqual([first, third]);
  });

  it('drops a reply older than the last delivered one', () => {
    const { client, current, frames, errors } = setup();
    const first = client.request(params(1));
    current().reply(frameResult(first));
    const second = client.request(params(2));
    current().reply(frameResult(second));
    current().reply(frameResult(first));
    current().reply({ type: 'error', id: first, error: 'stale' });
    expect(frames.map((f) => f.id)).toEqual([first, second]);
    expect(errors).toEqual([]);
  });

  it('passes an ErrorResult to onError without a restart and carries on', () => {
    const { client, current, workers, errors, frames } = setup();
    const first = client.request(params(1));
    current().reply({ type: 'error', id: first, error: 'level must be an integer ≥ 0, got -1.' });
    expect(errors).toEqual([{ message: 'level must be an integer ≥ 0, got -1.', restarted: false }]);
    const second = client.request(params(2));
    current().reply(frameResult(second));
    expect(workers).toHaveLength(1);
    expect(frames.map((f) => f.id)).toEqual([second]);
  });

  it('restarts a worker that does not answer within timeoutMs and re-sends the request once', () => {
    vi.useFakeTimers();
    const { client, workers, errors, frames } = setup();
    const id = client.request(params(4));
    vi.advanceTimersByTime(3999);
    expect(workers).toHaveLength(1);
    vi.advanceTimersByTime(1);
    expect(workers[0]!.terminated).toBe(true);
    expect(workers).toHaveLength(2);
    expect(errors).toEqual([{ message: 'The computation did not answer within 4 s and was restarted.', restarted: true }]);
    const resent = workers[1]!.frames();
    expect(resent.map((m) => m.id)).toEqual([id]);
    expect(Array.from(resent[0]!.points)).toEqual([4, 0, 1, 0, 1, 1, 0, 1]);
    workers[1]!.reply(frameResult(id));
    expect(frames.map((f) => f.id)).toEqual([id]);
  });

  it('names a custom timeout in seconds', () => {
    vi.useFakeTimers();
    const { client, errors } = setup(1500);
    client.request(params());
    vi.advanceTimersByTime(1500);
    expect(errors[0]!.message).toBe('The computation did not answer within 1.5 s and was restarted.');
  });

  it('after a second timeout of the same request, reports it and waits for the next request', () => {
    vi.useFakeTimers();
    const { client, workers, errors, frames } = setup();
    client.request(params());
    vi.advanceTimersByTime(4000);
    vi.advanceTimersByTime(4000);
    expect(workers).toHaveLength(3);
    expect(errors).toHaveLength(2);
    expect(errors[1]!.restarted).toBe(true);
    expect(errors[1]!.message).toMatch(/failed twice/);
    vi.advanceTimersByTime(60_000);
    expect(workers).toHaveLength(3);
    expect(workers[2]!.posted).toEqual([]);
    const next = client.request(params(5));
    expect(workers[2]!.frames().map((m) => m.id)).toEqual([next]);
    workers[2]!.reply(frameResult(next));
    expect(frames.map((f) => f.id)).toEqual([next]);
  });

  it('a reply in time clears the timeout', () => {
    vi.useFakeTimers();
    const { client, current, workers, errors } = setup();
    const id = client.request(params());
    vi.advanceTimersByTime(3000);
    current().reply(frameResult(id));
    vi.advanceTimersByTime(10_000);
    expect(workers).toHaveLength(1);
    expect(errors).toEqual([]);
  });

  it('restarts a worker that raises an error event and re-sends the request once; a second failure is reported', () => {
    const { client, workers, errors } = setup();
    const id = client.request(params(6));
    workers[0]!.raise();
    expect(workers[0]!.terminated).toBe(true);
    expect(errors).toEqual([{ message: 'The computation stopped unexpectedly and was restarted.', restarted: true }]);
    expect(workers[1]!.frames().map((m) => m.id)).toEqual([id]);
    workers[1]!.raise();
    expect(workers).toHaveLength(3);
    expect(errors).toHaveLength(2);
    expect(errors[1]!.message).toMatch(/^The computation stopped unexpectedly and was restarted\. .*failed twice/);
    expect(workers[2]!.posted).toEqual([]);
  });

  it('after a restart sends the waiting request, not the failed older one', () => {
    const { client, workers } = setup();
    client.request(params(1));
    const newer = client.request(params(2));
    workers[0]!.raise();
    expect(workers[1]!.frames().map((m) => m.id)).toEqual([newer]);
  });

  it('ignores a terminated worker: its late events change nothing', () => {
    vi.useFakeTimers();
    const { client, workers, frames } = setup();
    const id = client.request(params());
    const old = workers[0]!;
    const onmessage = old.onmessage;
    vi.advanceTimersByTime(4000);
    expect(old.onmessage).toBeNull();
    onmessage?.({ data: frameResult(id) } as MessageEvent<WorkerResponse>);
    workers[1]!.reply(frameResult(id));
    expect(frames.map((f) => f.id)).toEqual([id]);
  });

  it('crash() posts the crash test hook, and the error that follows restarts the worker', () => {
    const { client, workers, errors } = setup();
    client.crash();
    expect(workers[0]!.posted.map((p) => p.message)).toEqual([{ type: 'crash' }]);
    workers[0]!.raise();
    expect(workers).toHaveLength(2);
    expect(errors).toEqual([{ message: 'The computation stopped unexpectedly and was restarted.', restarted: true }]);
  });

  it('dispose() terminates the worker; later requests send nothing', () => {
    vi.useFakeTimers();
    const { client, workers } = setup();
    client.request(params());
    client.dispose();
    expect(workers[0]!.terminated).toBe(true);
    client.request(params());
    vi.advanceTimersByTime(10_000);
    expect(workers).toHaveLength(1);
    expect(workers[0]!.frames()).toHaveLength(1);
  });

  it('for any interleaving of requests and replies: one in flight, delivered ids increase, the newest is delivered', () => {
    fc.assert(
      fc.property(fc.array(fc.boolean(), { minLength: 1, maxLength: 40 }), (steps) => {
        const { client, current, frames } = setup();
        let newest = 0;
        let answered = 0;
        for (const isRequest of steps) {
          if (isRequest) newest = client.request(params());
          const sent = current().frames();
          expect(sent.length - answered).toBeLessThanOrEqual(1);
          if (!isRequest && sent.length > answered) current().reply(frameResult(sent[answered++]!.id));
        }
        for (let sent = current().frames(); sent.length > answered; sent = current().frames()) {
          current().reply(frameResult(sent[answered++]!.id));
        }
        const ids = frames.map((f) => f.id);
        expect(ids).toEqual([...ids].sort((a, b) => a - b));
        expect(new Set(ids).size).toBe(ids.length);
        if (newest > 0) expect(ids[ids.length - 1]).toBe(newest);
      }),
    );
  });
});

describe('createComputeClient supersede()', () => {
  it('takes the next id, drops the waiting request, and drops the older reply in flight', () => {
    const { client, current, frames } = setup();
    const first = client.request(params(1));
    client.request(params(2));
    const local = client.supersede();
    expect(local).toBeGreaterThan(first);
    current().reply(frameResult(first));
    expect(frames).toEqual([]);
    expect(current().frames().map((f) => f.id)).toEqual([first]);
    const next = client.request(params(3));
    expect(next).toBeGreaterThan(local);
    expect(current().frames().map((f) => f.id)).toEqual([first, next]);
  });

  it('a superseded request whose worker crashes is neither re-sent nor reported', () => {
    const { client, workers, errors } = setup();
    client.request(params(1));
    client.supersede();
    workers[0]!.raise();
    expect(workers).toHaveLength(2);
    expect(workers[1]!.frames()).toEqual([]);
    expect(errors).toEqual([]);
  });

  it('restarts a worker that keeps failing later and later, and after MAX_RESTARTS failures in a row stops and says to reload', () => {
    vi.useFakeTimers();
    const { client, workers, errors } = setup();
    client.request(params());
    workers[0]!.raise();
    workers[1]!.raise();
    // The first two restarts are at once; the third waits 250 ms, the fourth 500 ms, the fifth 1 s.
    expect(workers).toHaveLength(3);
    workers[2]!.raise();
    expect(workers).toHaveLength(3);
    vi.advanceTimersByTime(249);
    expect(workers).toHaveLength(3);
    vi.advanceTimersByTime(1);
    expect(workers).toHaveLength(4);
    workers[3]!.raise();
    vi.advanceTimersByTime(499);
    expect(workers).toHaveLength(4);
    vi.advanceTimersByTime(1);
    expect(workers).toHaveLength(5);
    workers[4]!.raise();
    vi.advanceTimersByTime(1000);
    expect(workers).toHaveLength(6);
    workers[5]!.raise();
    vi.advanceTimersByTime(60_000);
    expect(workers).toHaveLength(MAX_RESTARTS + 1);
    expect(errors[errors.length - 1]).toEqual({ message: `The computation failed ${MAX_RESTARTS + 1} times in a row and was stopped. Reload the page to try again.`, restarted: false });
    expect(workers.every((w) => w.terminated)).toBe(true);
  });

  it('a reply between failures starts the count again', () => {
    vi.useFakeTimers();
    const { client, workers } = setup();
    for (let round = 0; round < 4; round++) {
      const id = client.request(params(round));
      workers[workers.length - 1]!.raise();
      const resent = workers[workers.length - 1]!;
      resent.reply(frameResult(resent.frames()[0]?.id ?? id));
    }
    // Each failure was the first in a row: every restart was at once.
    expect(workers).toHaveLength(5);
  });
});

