import type { FrameRequest } from './protocol';

/** Runs a task later, from a fresh macrotask (MessageChannel or setTimeout 0). */
export type Defer = (task: () => void) => void;

export interface Scheduler {
  /** Queue a request; it replaces any request still waiting, which is then never run. */
  submit(request: FrameRequest): void;
  /** Forget the waiting request if it has this id; a running or finished one is unaffected. */
  cancel(id: number): void;
}

/**
 * Coalesces frame requests: at most one waits, and it runs from a deferred task, so a burst of
 * messages queued behind a long computation runs only the newest of them.
 */
export function createScheduler(run: (request: FrameRequest) => void, defer: Defer): Scheduler {
  let waiting: FrameRequest | null = null;
  let scheduled = false;

  function flush(): void {
    scheduled = false;
    const request = waiting;
    waiting = null;
    if (request) run(request);
  }

  return {
    submit(request) {
      waiting = request;
      if (!scheduled) {
        scheduled = true;
        defer(flush);
      }
    },
    cancel(id) {
      if (waiting?.id === id) waiting = null;
    },
  };
}

/** A Defer that posts to a MessageChannel: a macrotask without setTimeout's clamping. */
export function messageChannelDefer(): Defer {
  const channel = new MessageChannel();
  const tasks: (() => void)[] = [];
  channel.port1.onmessage = () => tasks.shift()?.();
  return (task) => {
    tasks.push(task);
    channel.port2.postMessage(null);
  };
}
