/// <reference lib="webworker" />
import { buffersIn, runJob, type JobRequest } from './jobs/registry';

// The teaching worker: figures, cascades, S f and B-bases, apart from the frame worker so that a
// long job never delays a drag.
const scope = self as unknown as DedicatedWorkerGlobalScope;
scope.onmessage = (event: MessageEvent<JobRequest>) => {
  const response = runJob(event.data);
  scope.postMessage(response, buffersIn(response));
};
