/// <reference lib="webworker" />
import { runConversion } from './convertJob';
import type { ConvertRequest } from './convertProtocol';

// A fit to a fine tolerance takes seconds: it runs here, so that the dialog and the page stay live.
const scope = self as unknown as DedicatedWorkerGlobalScope;
scope.onmessage = (event: MessageEvent<ConvertRequest>) => scope.postMessage(runConversion(event.data));
