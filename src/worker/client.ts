import type { FrameRequest, FrameResult, WorkerRequest, WorkerResponse } from './protocol';
import { recycleList, requestTransferList } from './transfer';
import { num, t } from '../i18n/catalog';
import { MAX_RESTARTS } from '../core/budgets';
import { coreErrorText } from '../i18n/coreErrors';

/** The part of a Worker that the client uses, so that tests can pass a fake. */
export interface WorkerLike {
  postMessage(message: WorkerRequest, transfer: Transferable[]): void;
  terminate(): void;
  onmessage: ((event: MessageEvent<WorkerResponse>) => void) | null;
  onerror: ((event: ErrorEvent) => void) | null;
  onmessageerror: ((event: MessageEvent) => void) | null;
}

/** What a caller asks for: a frame request without the type and id that the client adds. */
export type FrameParams = Omit<FrameRequest, 'type' | 'id'>;

/** How a client starts workers and where it delivers frames and errors. */
export interface ComputeClientOptions {
  readonly spawn: () => WorkerLike;
  readonly onFrame: (result: FrameResult) => void;
  readonly onError: (message: string, detail: { readonly restarted: boolean }) => void;
  /** How long a request may run before the worker is taken to be stuck. */
  readonly timeoutMs?: number;
}

const FIRST_BACKOFF_MS = 250;

/** The handle the app keeps: ask for frames, and stop the worker when done. */
export interface ComputeClient {
  /** Asks for a frame and returns its id; it replaces any request that has not been sent yet. */
  request(params: FrameParams): number;
  /**
   * Takes the next id for a frame computed elsewhere (on the main thread): the waiting request is dropped, and
   * the reply of the one in flight, being older, will be too. Returns the id.
   */
  supersede(): number;
  /**
   * Hands a frame's curve and polygon buffers back to the worker to compute into; they are transferred,
   * so the caller must no longer read result.curve or result.levels (they become empty).
   */
  recycle(result: FrameResult): void;
  /** Test hook: makes the worker throw an uncaught error. */
  crash(): void;
  /** Stops the worker; later requests do nothing. */
  dispose(): void;
}

interface Flight {
  readonly request: FrameRequest;
  readonly timer: ReturnType<typeof setTimeout>;
  /** This is the one re-send after a restart; a second failure is only reported. */
  readonly resent: boolean;
}

/**
 * The main thread's side of the compute worker. At most one request is in flight and at most one
 * waits (the newest); a reply older than the last delivered one is dropped. A worker that raises an
 * error or does not answer within timeoutMs is replaced, and the newest request is sent once more. A worker that
 * keeps failing with no reply in between (its script gone after a deploy, say) is restarted later and later, and
 * after MAX_RESTARTS failures in a row no more: the user is told to reload.
 */
export function createComputeClient(options: ComputeClientOptions): ComputeClient {
  const { spawn, onFrame, onError, timeoutMs = 4000 } = options;
  let worker: WorkerLike | null = start();
  let flight: Flight | null = null;
  let failures = 0;
  let backoff: ReturnType<typeof setTimeout> | null = null;
  let waiting: FrameRequest | null = null;
  let nextId = 1;
  let lastAnswered = 0;
  let disposed = false;

  function start(): WorkerLike {
    const created = spawn();
    created.onmessage = (event) => receive(event.data);
    created.onerror = (event) => {
      // Handled here: without this the browser also reports it as an uncaught page error.
      event.preventDefault();
      restart(t('worker.stopped'));
    };
    created.onmessageerror = () => restart(t('worker.unreadable'));
    return created;
  }

  function send(request: FrameRequest, resent: boolean): void {
    // A private copy is transferred, so the caller's array stays usable and a re-send is possible.
    const message: FrameRequest = { ...request, points: request.points.slice() };
    const timer = setTimeout(() => restart(t('worker.timeout', { time: formatSeconds(timeoutMs) })), timeoutMs);
    flight = { request, timer, resent };
    worker?.postMessage(message, requestTransferList(message));
  }

  function sendWaiting(): void {
    if (flight || !waiting || worker === null) return;
    const request = waiting;
    waiting = null;
    send(request, false);
  }

  function receive(response: WorkerResponse): void {
    failures = 0;
    if (flight?.request.id === response.id) {
      clearTimeout(flight.timer);
      flight = null;
    }
    if (response.id > lastAnswered) {
      lastAnswered = response.id;
      if (response.type === 'frame') onFrame(response);
      // The worker has no catalog: its words (the core's, in English) are said in the page's language here.
      else onError(coreErrorText(response.error), { restarted: false });
    }
    sendWaiting();
  }

  function restart(message: string): void {
    const failed = flight;
    if (failed) clearTimeout(failed.timer);
    flight = null;
    if (worker !== null) stop(worker);
    worker = null;
    failures++;
    if (failures > MAX_RESTARTS) {
      onError(t('worker.failedTimes', { count: String(failures) }), { restarted: false });
      return;
    }
    if (failures <= 2) resume(message, failed);
    else backoff = setTimeout(() => resume(message, failed), FIRST_BACKOFF_MS * 2 ** (failures - 3));
  }

  function resume(message: string, failed: Flight | null): void {
    backoff = null;
    if (disposed) return;
    worker = start();
    // A request superseded by a newer frame is not sent again, and its failure need not be told.
    if (failed && failed.request.id < lastAnswered && !waiting) return;
    if (waiting) {
      onError(message, { restarted: true });
      sendWaiting();
    } else if (failed && !failed.resent) {
      onError(message, { restarted: true });
      send(failed.request, true);
    } else if (failed) {
      onError(t('refuse.worker.twice', { message }), { restarted: true });
    } else {
      onError(message, { restarted: true });
    }
  }

  return {
    request(params) {
      const id = nextId++;
      if (disposed) return id;
      waiting = { ...params, type: 'frame', id };
      sendWaiting();
      return id;
    },
    supersede() {
      const id = nextId++;
      waiting = null;
      lastAnswered = Math.max(lastAnswered, id);
      return id;
    },
    recycle(result) {
      const buffers = recycleList(result);
      if (disposed || buffers.length === 0) return;
      try {
        worker?.postMessage({ type: 'recycle', buffers }, buffers);
      } catch {
        // An already detached buffer: nothing to hand back, and nothing lost.
      }
    },
    crash() {
      if (!disposed) worker?.postMessage({ type: 'crash' }, []);
    },
    dispose() {
      disposed = true;
      if (flight) clearTimeout(flight.timer);
      if (backoff !== null) clearTimeout(backoff);
      flight = null;
      waiting = null;
      if (worker !== null) stop(worker);
      worker = null;
    },
  };
}

function stop(worker: WorkerLike): void {
  worker.onmessage = null;
  worker.onerror = null;
  worker.onmessageerror = null;
  worker.terminate();
}

function formatSeconds(ms: number): string {
  return `${num(Number((ms / 1000).toFixed(1)))} s`;
}
