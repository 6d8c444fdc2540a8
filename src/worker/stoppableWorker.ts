/** The part of a Worker a stoppable client uses. */
export interface StoppableWorkerLike<Request> {
  postMessage(message: Request): void;
  terminate(): void;
  onmessage: ((event: MessageEvent) => void) | null;
  onerror: ((event: ErrorEvent) => void) | null;
}

export interface StoppableWorker<Request extends { readonly id: number }, Response extends { readonly id: number }> {
  /** The answer to the newest request; an older one still running is stopped and resolves to null. */
  run(request: Omit<Request, 'id'>): Promise<Response | null>;
}

/**
 * A worker for one long computation at a time, started on first use. A newer request terminates the worker that
 * runs an older one, since a fit or a conversion cannot be interrupted otherwise. Where no worker can start, or
 * one fails, every request from then on runs on the page.
 */
export function createStoppableWorker<Request extends { readonly id: number }, Response extends { readonly id: number }>(
  spawn: () => StoppableWorkerLike<Request>,
  onPage: (request: Request) => Response | Promise<Response>,
): StoppableWorker<Request, Response> {
  let worker: StoppableWorkerLike<Request> | null = null;
  let busy: { readonly id: number; readonly resolve: (response: Response | null) => void } | null = null;
  let nextId = 0;
  let broken = false;
  const stop = (): void => {
    worker?.terminate();
    worker = null;
  };
  return {
    run(input) {
      const request = { ...input, id: ++nextId } as Request;
      if (busy !== null) {
        busy.resolve(null);
        busy = null;
        stop();
      }
      if (broken) return Promise.resolve(onPage(request));
      return new Promise((resolve) => {
        try {
          worker ??= spawn();
        } catch {
          broken = true;
          resolve(onPage(request));
          return;
        }
        busy = { id: request.id, resolve };
        worker.onmessage = (event: MessageEvent<Response>) => {
          if (busy?.id !== event.data.id) return;
          busy = null;
          resolve(event.data);
        };
        worker.onerror = (event) => {
          event.preventDefault();
          broken = true;
          stop();
          if (busy?.id === request.id) busy = null;
          resolve(onPage(request));
        };
        worker.postMessage(request);
      });
    },
  };
}
