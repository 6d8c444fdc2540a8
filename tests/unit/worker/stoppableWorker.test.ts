import { describe, expect, it } from 'vitest';
import { createStoppableWorker, type StoppableWorkerLike } from '../../../src/worker/stoppableWorker';

interface Req { readonly id: number; readonly x: number }
interface Res { readonly id: number; readonly y: number }

/** A worker that holds what it was sent until the test answers or fails it. */
class FakeWorker implements StoppableWorkerLike<Req> {
  sent: Req[] = [];
  terminated = false;
  onmessage: ((event: MessageEvent) => void) | null = null;
  onerror: ((event: ErrorEvent) => void) | null = null;
  postMessage(message: Req): void {
    this.sent.push(message);
  }
  terminate(): void {
    this.terminated = true;
  }
  answer(y: number): void {
    const id = this.sent.at(-1)!.id;
    this.onmessage?.({ data: { id, y } } as MessageEvent);
  }
  fail(): void {
    this.onerror?.({ preventDefault() {} } as ErrorEvent);
  }
}

const onPage = (request: Req): Res => ({ id: request.id, y: -request.x });

describe('createStoppableWorker', () => {
  it('answers a request from its worker, started once and reused', async () => {
    const spawned: FakeWorker[] = [];
    const client = createStoppableWorker<Req, Res>(() => {
      spawned.push(new FakeWorker());
      return spawned.at(-1)!;
    }, onPage);
    const first = client.run({ x: 1 });
    spawned[0]!.answer(10);
    expect(await first).toEqual({ id: 1, y: 10 });
    const second = client.run({ x: 2 });
    spawned[0]!.answer(20);
    expect(await second).toEqual({ id: 2, y: 20 });
    expect(spawned).toHaveLength(1);
  });

  it('a newer request stops the worker running an older one, which resolves to null', async () => {
    const spawned: FakeWorker[] = [];
    const client = createStoppableWorker<Req, Res>(() => {
      spawned.push(new FakeWorker());
      return spawned.at(-1)!;
    }, onPage);
    const older = client.run({ x: 1 });
    const newer = client.run({ x: 2 });
    expect(await older).toBeNull();
    expect(spawned[0]!.terminated).toBe(true);
    expect(spawned).toHaveLength(2);
    spawned[1]!.answer(7);
    expect(await newer).toEqual({ id: 2, y: 7 });
  });

  it('runs on the page when no worker can start, and after a worker fails', async () => {
    const none = createStoppableWorker<Req, Res>(() => {
      throw new Error('no workers here');
    }, onPage);
    expect(await none.run({ x: 3 })).toEqual({ id: 1, y: -3 });

    let spawns = 0;
    const worker = new FakeWorker();
    const failing = createStoppableWorker<Req, Res>(() => {
      spawns++;
      return worker;
    }, onPage);
    const pending = failing.run({ x: 4 });
    worker.fail();
    expect(await pending).toEqual({ id: 1, y: -4 });
    expect(worker.terminated).toBe(true);
    expect(await failing.run({ x: 5 })).toEqual({ id: 2, y: -5 });
    expect(spawns).toBe(1);
  });
});
