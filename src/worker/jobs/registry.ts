import type { Result } from '../../core/index';
import { bbasis } from './bbasis';
import { cascade } from './cascade';
import { operator } from './operator';
import { sweep } from './sweep';

/** Every job the teaching worker runs: a pure function of plain data on the core. */
export const jobs = { bbasis, cascade, operator, sweep } as const;

export type Jobs = typeof jobs;
export type JobKind = keyof Jobs;
export type JobInput<K extends JobKind> = Parameters<Jobs[K]>[0];
export type JobOutput<K extends JobKind> = ReturnType<Jobs[K]>;

export interface JobRequest<K extends JobKind = JobKind> {
  readonly type: 'job';
  readonly id: number;
  readonly kind: K;
  readonly input: JobInput<K>;
}

export type JobResponse<K extends JobKind = JobKind> =
  { readonly type: 'job'; readonly id: number; readonly kind: K } & Result<{ readonly output: JobOutput<K> }>;

/** Runs one job; a RangeError (or any error) becomes a failed response with its message. */
export function runJob<K extends JobKind>(request: JobRequest<K>): JobResponse<K> {
  const { id, kind } = request;
  try {
    const run = jobs[kind] as (input: JobInput<K>) => JobOutput<K>;
    return { type: 'job', id, kind, ok: true, output: run(request.input) };
  } catch (error) {
    return { type: 'job', id, kind, ok: false, error: error instanceof Error ? error.message : String(error) };
  }
}

/** Every typed-array buffer inside a value, once each, so a reply moves them instead of copying. */
export function buffersIn(value: unknown, found = new Set<ArrayBuffer>(), depth = 0): ArrayBuffer[] {
  if (depth > 8 || value === null || typeof value !== 'object') return [...found];
  if (ArrayBuffer.isView(value)) {
    if (value.buffer instanceof ArrayBuffer) found.add(value.buffer);
  } else {
    for (const item of Object.values(value)) buffersIn(item, found, depth + 1);
  }
  return [...found];
}
