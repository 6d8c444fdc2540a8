import fc from 'fast-check';
import { expect } from 'vitest';
import { makeMask, type Scheme } from '../../../src/schemes/index';
import type { FrameRequest, FrameResult, WorkerResponse } from '../../../src/worker/protocol';
import { frameRequest } from './fixtures';

export const chaikin: Scheme = { family: 'bspline', N: 2, M: 2 };
export const schemes: Scheme[] = [
  chaikin,
  { family: 'bspline', N: 3, M: 3 },
  { family: 'pitolli', h: 0.5, N: 3, M: 2 },
  { family: 'pitolli', h: 0.25, N: 2, M: 3 },
  { family: 'gpp', m: 3, h: 4 },
  { family: 'gpp', m: 5, h: 6, l: 2 },
];

export function frame(response: WorkerResponse): FrameResult {
  if (response.type !== 'frame') throw new Error(`expected a frame, got the error "${response.error}"`);
  return response;
}

export function message(response: WorkerResponse): string {
  if (response.type !== 'error') throw new Error('expected an error result');
  return response.error;
}

export function thrownMessage(action: () => unknown): string {
  try {
    action();
  } catch (error) {
    if (error instanceof RangeError) return error.message;
  }
  throw new Error('expected a RangeError');
}

export function expectClose(actual: Float64Array, expected: ArrayLike<number>, tolerance = 1e-12): void {
  expect(actual.length).toBe(expected.length);
  for (let i = 0; i < actual.length; i++) expect(Math.abs(actual[i]! - expected[i]!)).toBeLessThanOrEqual(tolerance);
}

export const arbitraryRequest = fc.record({
  scheme: fc.constantFrom(...schemes),
  closed: fc.boolean(),
  level: fc.integer({ min: 0, max: 4 }),
  extra: fc.integer({ min: 0, max: 3 }),
  levels: fc.integer({ min: 0, max: 5 }),
  coordinates: fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: 28, maxLength: 28 }),
});

export type RequestParts = typeof arbitraryRequest extends fc.Arbitrary<infer T> ? T : never;

export function requestOf(r: RequestParts): FrameRequest {
  const mask = makeMask(r.scheme);
  const L = (mask.coefficients.length - 1) / (mask.dilation - 1);
  const n = Math.max(2, L) + r.extra;
  return frameRequest(1, {
    scheme: r.scheme,
    closed: r.closed,
    level: r.level,
    levels: r.levels,
    points: Float64Array.from(r.coordinates.slice(0, 2 * n)),
  });
}

