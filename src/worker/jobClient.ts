import { buffersIn, type JobInput, type JobKind, type JobOutput, type JobRequest, type JobResponse } from './jobs/registry';

import type { Result } from '../core/index';
import { t } from '../i18n/catalog';

export type JobResult<K extends JobKind> = Result<{ readonly output: JobOutput<K> }>;

/** The part of a Worker the job client uses. */
export interface JobWorkerLike {
  postMessage(message: JobRequest, transfer: Transferable[]): void;
  terminate(): void;
  onmessage: ((event: MessageEvent<JobResponse>) => void) | null;
  onerror: ((event: ErrorEvent) => void) | null;
}

export interface JobClient {
  /** Runs a job; on each channel only the newest job's answer is delivered. */
  run<K extends JobKind>(channel: string, kind: K, input: JobInput<K>, done: (result: JobResult<K>) => void): void;
  dispose(): void;
}

interface Pending {
  readonly channel: string;
  readonly done: (result: JobResult<JobKind>) => void;
  readonly timer: ReturnType<typeof setTimeout>;
}

/**
 * The main thread's side of the teaching worker, started on first use. A worker that fails or does
 * not answer within timeoutMs is replaced, and the jobs it held are answered with the reason.
 */
export function createJobClient(spawn: () => JobWorkerLike, timeoutMs = 10_000): JobClient {
  let worker: JobWorkerLike | null = null;
  let nextId = 1;
  const newest = new Map<string, number>();
  const pending = new Map<number, Pending>();

  function fail(message: string): void {
    if (worker) {
      worker.onmessage = null;
      worker.onerror = null;
      worker.terminate();
    }
    worker = null;
    for (const [id, job] of pending) {
      clearTimeout(job.timer);
      if (newest.get(job.channel) === id) job.done({ ok: false, error: message });
    }
    pending.clear();
  }

  function ensure(): JobWorkerLike {
    if (worker) return worker;
    const created = spawn();
    created.onmessage = (event) => {
      const response = event.data;
      const job = pending.get(response.id);
      if (!job) return;
      clearTimeout(job.timer);
      pending.delete(response.id);
      if (newest.get(job.channel) !== response.id) return;
      job.done(response.ok ? { ok: true, output: response.output } : { ok: false, error: response.error });
    };
    created.onerror = (event) => {
      event.preventDefault();
      fail(t('worker.teachStopped'));
    };
    worker = created;
    return created;
  }

  return {
    run(channel, kind, input, done) {
      const id = nextId++;
      newest.set(channel, id);
      const timer = setTimeout(() => fail(t('worker.teachTimeout', { s: timeoutMs / 1000 })), timeoutMs);
      pending.set(id, { channel, done: done as Pending['done'], timer });
      const request = { type: 'job', id, kind, input } as JobRequest;
      ensure().postMessage(request, buffersIn(input));
    },
    dispose() {
      fail('stopped');
      newest.clear();
    },
  };
}
