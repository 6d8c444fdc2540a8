import { createBufferPool } from './bufferPool';
import { computeFrame, errorResult } from './compute';
import type { WorkerRequest, WorkerResponse } from './protocol';
import { createScheduler, type Defer } from './scheduler';
import { createSchemeCache } from './schemeCache';
import { responseTransferList } from './transfer';

/** Where the actor sends replies: postMessage with a transfer list. */
export type Post = (response: WorkerResponse, transfer: ArrayBuffer[]) => void;

/**
 * The worker's message handler, apart from the global scope: frame requests are coalesced (the newest
 * waiting one runs), every reply is posted with its buffers transferred, buffers handed back are
 * computed into again, and no exception escapes.
 */
export function createComputeActor(post: Post, defer: Defer): (message: WorkerRequest) => void {
  const pool = createBufferPool();
  const cache = createSchemeCache(8, pool);
  const scheduler = createScheduler((request) => {
    let response: WorkerResponse;
    try {
      response = computeFrame(request, cache, pool);
    } catch (error) {
      response = errorResult(request.id, `The computation failed: ${error instanceof Error ? error.message : String(error)}`);
    }
    try {
      post(response, responseTransferList(response));
    } catch (error) {
      post(errorResult(request.id, `The result could not be sent: ${error instanceof Error ? error.message : String(error)}`), []);
    }
  }, defer);

  return (message) => {
    switch (message.type) {
      case 'frame':
        scheduler.submit(message);
        break;
      case 'cancel':
        scheduler.cancel(message.id);
        break;
      case 'recycle':
        for (const buffer of message.buffers) pool.give(buffer);
        break;
      case 'crash':
        // Test hook: an uncaught error in a later task, as a real fault would be.
        setTimeout(() => {
          throw new Error('Crash requested (test hook).');
        }, 0);
        break;
    }
  };
}
