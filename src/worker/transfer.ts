import type { FrameRequest, FrameResult, WorkerResponse } from './protocol';

/** The buffers of every Float64Array in a response, each once: they move to the receiver, not copied. */
export function responseTransferList(response: WorkerResponse): ArrayBuffer[] {
  if (response.type === 'error') return [];
  const arrays = [response.mask, response.curve, response.phi.x, response.phi.y, response.info.remainder, ...response.levels];
  return distinctBuffers(arrays);
}

/** The buffers of a drawn frame that the worker can compute into again: the curve's, the polygons' and φ's. */
export function recycleList(result: FrameResult): ArrayBuffer[] {
  return distinctBuffers([result.curve, ...result.levels, result.phi.x, result.phi.y]);
}

/** The buffer of a request's control points. */
export function requestTransferList(request: FrameRequest): ArrayBuffer[] {
  return distinctBuffers([request.points]);
}

// Listing one buffer twice makes postMessage throw a DataCloneError.
function distinctBuffers(arrays: readonly Float64Array[]): ArrayBuffer[] {
  const buffers = new Set<ArrayBuffer>();
  for (const array of arrays) {
    if (array.buffer instanceof ArrayBuffer) buffers.add(array.buffer);
  }
  return [...buffers];
}
