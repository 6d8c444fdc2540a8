import { maskInfo } from '../../../src/core/index';
import { makeMask } from '../../../src/schemes/index';
import type { FrameRequest, FrameResult, WorkerResponse } from '../../../src/worker/protocol';

/** A valid frame request: a closed square under Chaikin's mask. */
export function frameRequest(id: number, overrides: Partial<FrameRequest> = {}): FrameRequest {
  return {
    type: 'frame',
    id,
    scheme: { family: 'bspline', N: 2, M: 2 },
    points: new Float64Array([0, 0, 1, 0, 1, 1, 0, 1]),
    closed: true,
    ends: 'free',
    level: 2,
    phiLevel: 3,
    levels: 0,
    ...overrides,
  };
}

/** A stand-in FrameResult for Chaikin's mask with its own buffers, as a worker would send it. */
export function frameResult(id: number): FrameResult {
  return {
    type: 'frame',
    id,
    scheme: { family: 'bspline', N: 2, M: 2 },
    mask: new Float64Array([0.25, 0.75, 0.75, 0.25]),
    dilation: 2,
    curve: new Float64Array([id, id]),
    phi: { x: new Float64Array([0, 1]), y: new Float64Array([0, 0]) },
    phiLevel: 0,
    levels: [],
    info: maskInfo(makeMask({ family: 'bspline', N: 2, M: 2 })),
    level: 2,
    computeMs: 1,
    schemeMs: 0,
  };
}

/** Every Float64Array anywhere inside a value, found by walking it (independently of the code under test). */
export function float64Arrays(value: unknown, found: Float64Array[] = []): Float64Array[] {
  if (value instanceof Float64Array) found.push(value);
  else if (Array.isArray(value)) for (const item of value) float64Arrays(item, found);
  else if (typeof value === 'object' && value !== null) for (const item of Object.values(value)) float64Arrays(item, found);
  return found;
}

export type { WorkerResponse };
