/// <reference lib="webworker" />
import { runFitRequest, type FitRequest } from './fitJobs';

// A fit of 200 points solves a 400-unknown system several times: it runs here, so that the page stays live.
const scope = self as unknown as DedicatedWorkerGlobalScope;
scope.onmessage = (event: MessageEvent<FitRequest>) => scope.postMessage(runFitRequest(event.data));
