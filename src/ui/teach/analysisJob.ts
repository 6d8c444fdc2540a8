import type { JobInput, JobKind, JobOutput } from '../../worker/jobs/registry';
import type { TeachContext } from './context';
import { coreErrorText } from '../../i18n/coreErrors';

/** The newest answer of an analysis panel's job: its output, or the error to show (prefixed, in the page's language), never both. */
export interface AnalysisJob<K extends JobKind> {
  readonly output: JobOutput<K> | null;
  readonly error: string;
  /** Runs the job for this input unless it was the last one sent; answered() follows its answer. */
  send(input: JobInput<K>): void;
}

export function createAnalysisJob<K extends JobKind>(context: TeachContext, channel: string, kind: K, errorPrefix: string, answered: () => void, says: (refusal: string) => string = coreErrorText): AnalysisJob<K> {
  let sentKey = '';
  let output: JobOutput<K> | null = null;
  let error = '';
  return {
    get output() {
      return output;
    },
    get error() {
      return error;
    },
    send(input) {
      const key = JSON.stringify(input);
      if (key === sentKey) return;
      sentKey = key;
      context.jobs.run(channel, kind, input, (result) => {
        output = result.ok ? result.output : null;
        error = result.ok ? '' : `${errorPrefix}${says(result.error)}`;
        answered();
      });
    },
  };
}
