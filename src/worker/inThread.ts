import { createComputeActor } from './actor';
import type { WorkerLike } from './client';
import type { JobWorkerLike } from './jobClient';
import { runJob } from './jobs/registry';
import { messageChannelDefer } from './scheduler';

/**
 * Stand-ins for the workers where a Worker cannot be constructed (a host page's worker-src policy, say): the same
 * actor and jobs on this thread, each reply in a task of its own, so that the clients, their caps and their
 * newest-wins rules work unchanged. Nothing is transferred: the buffers never leave this thread.
 */
export function inThreadComputeWorker(): WorkerLike {
  let stopped = false;
  const worker: WorkerLike = {
    onmessage: null,
    onerror: null,
    onmessageerror: null,
    postMessage: (message) => handle(message),
    terminate: () => void (stopped = true),
  };
  const handle = createComputeActor((response) => {
    setTimeout(() => {
      if (!stopped) worker.onmessage?.(new MessageEvent('message', { data: response }));
    }, 0);
  }, messageChannelDefer());
  return worker;
}

export function inThreadJobWorker(): JobWorkerLike {
  let stopped = false;
  const worker: JobWorkerLike = {
    onmessage: null,
    onerror: null,
    postMessage(request) {
      setTimeout(() => {
        if (stopped) return;
        const response = runJob(request);
        worker.onmessage?.(new MessageEvent('message', { data: response }));
      }, 0);
    },
    terminate: () => void (stopped = true),
  };
  return worker;
}

/** Runs `spawn`, or says why it failed and gives the stand-in: the app goes on, on this thread. */
export function spawnOr<W>(spawn: () => W, standIn: () => W, onFallback: (reason: string) => void): W {
  try {
    return spawn();
  } catch (error) {
    onFallback(error instanceof Error ? `${error.name}: ${error.message}` : String(error));
    return standIn();
  }
}
