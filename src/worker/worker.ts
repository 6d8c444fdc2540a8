/// <reference lib="webworker" />
import { createComputeActor } from './actor';
import type { WorkerRequest } from './protocol';
import { messageChannelDefer } from './scheduler';

// The module worker entry: it only connects the actor to the worker's global scope.
const scope = self as unknown as DedicatedWorkerGlobalScope;
const handle = createComputeActor((response, transfer) => scope.postMessage(response, transfer), messageChannelDefer());
scope.onmessage = (event: MessageEvent<WorkerRequest>) => handle(event.data);
