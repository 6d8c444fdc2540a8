import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { FrameRequest } from '../../../src/worker/protocol';
import { createScheduler, messageChannelDefer } from '../../../src/worker/scheduler';
import { frameRequest } from './fixtures';

function manualScheduler() {
  const tasks: (() => void)[] = [];
  const ran: number[] = [];
  const scheduler = createScheduler((request: FrameRequest) => ran.push(request.id), (task) => tasks.push(task));
  const flush = () => {
    while (tasks.length > 0) tasks.shift()!();
  };
  return { scheduler, tasks, ran, flush };
}

describe('createScheduler', () => {
  it('runs nothing until the deferred task runs', () => {
    const { scheduler, ran, tasks } = manualScheduler();
    scheduler.submit(frameRequest(1));
    expect(ran).toEqual([]);
    expect(tasks).toHaveLength(1);
  });

  it('runs only the newest of a burst of queued requests, from one deferred task', () => {
    const { scheduler, ran, tasks, flush } = manualScheduler();
    for (let id = 1; id <= 5; id++) scheduler.submit(frameRequest(id));
    expect(tasks).toHaveLength(1);
    flush();
    expect(ran).toEqual([5]);
  });

  it('cancel(id) drops the waiting request with that id', () => {
    const { scheduler, ran, flush } = manualScheduler();
    scheduler.submit(frameRequest(7));
    scheduler.cancel(7);
    flush();
    expect(ran).toEqual([]);
  });

  it('cancel(id) leaves a waiting request with another id alone', () => {
    const { scheduler, ran, flush } = manualScheduler();
    scheduler.submit(frameRequest(8));
    scheduler.cancel(7);
    flush();
    expect(ran).toEqual([8]);
  });

  it('schedules again for requests that arrive after a run', () => {
    const { scheduler, ran, flush } = manualScheduler();
    scheduler.submit(frameRequest(1));
    flush();
    scheduler.submit(frameRequest(2));
    scheduler.submit(frameRequest(3));
    flush();
    expect(ran).toEqual([1, 3]);
  });

  it('for any bursts of requests, runs exactly the last request of each burst', () => {
    fc.assert(
      fc.property(fc.array(fc.array(fc.nat(1000), { minLength: 1, maxLength: 8 }), { maxLength: 10 }), (bursts) => {
        const { scheduler, ran, flush } = manualScheduler();
        for (const burst of bursts) {
          for (const id of burst) scheduler.submit(frameRequest(id));
          flush();
        }
        expect(ran).toEqual(bursts.map((burst) => burst[burst.length - 1]));
      }),
    );
  });
});

describe('messageChannelDefer', () => {
  it('runs deferred tasks after the current task, in order', async () => {
    const defer = messageChannelDefer();
    const order: string[] = [];
    defer(() => order.push('first'));
    defer(() => order.push('second'));
    order.push('sync');
    await new Promise((resolve) => setTimeout(resolve, 20));
    expect(order).toEqual(['sync', 'first', 'second']);
  });
});
