import { describe, expect, it } from 'vitest';
import type { Scheme } from '../../../src/schemes/index';
import { createLocalCompute } from '../../../src/worker/localCompute';
import type { FrameResult } from '../../../src/worker/protocol';
import { frame } from './computeFixtures';
import { frameRequest } from './fixtures';

const { type: _type, id: _id, ...params } = frameRequest(1);

/** A frame of `scheme` as if it had taken `ms` to compute, `schemeMs` of them on its mask, properties and φ. */
function timed(scheme: Scheme, ms: number, schemeMs = 0): FrameResult {
  const local = createLocalCompute();
  return { ...frame(local.compute({ ...params, scheme }, 1)), computeMs: ms, schemeMs };
}

const valuesOf = (result: FrameResult): number => result.curve.length + result.levels.reduce((sum, level) => sum + level.length, 0);

describe('LocalCompute', () => {
  it('warms a frame ahead without changing it, and leaves a fault for compute to report', () => {
    const warmed = createLocalCompute();
    // The mask's properties first, then φ; nothing is left after.
    expect(warmed.warm(params)).toBe(true);
    expect(warmed.warm(params)).toBe(false);
    expect(warmed.warm(params)).toBe(false);
    const fresh = frame(createLocalCompute().compute(params, 3));
    const result = frame(warmed.compute(params, 3));
    expect(result.curve).toEqual(fresh.curve);
    expect(result.info).toEqual(fresh.info);
    expect(result.phi).toEqual(fresh.phi);
    const bad = { ...params, phiLevel: -1 };
    expect(() => warmed.warm(bad)).not.toThrow();
    expect(warmed.compute(bad, 4).type).toBe('error');
  });

  it('knows no compute rate before a frame', () => {
    expect(createLocalCompute().rate()).toBeNull();
  });

  it('learns the rate as ms per number of the curve and polygons, leaving out the scheme time (a change of N)', () => {
    const local = createLocalCompute();
    const result = timed({ family: 'bspline', N: 3, M: 2 }, 10, 6);
    local.learn(result);
    expect(local.rate()).toBeCloseTo(4 / valuesOf(result), 15);
  });

  it('keeps the median through one slow frame among fast ones (a first run of a kernel, a pre-emption)', () => {
    const local = createLocalCompute();
    const fast = timed(params.scheme, 1);
    for (let i = 0; i < 4; i++) local.learn(fast);
    local.learn(timed(params.scheme, 1000));
    expect(local.rate()).toBeCloseTo(1 / valuesOf(fast), 15);
  });

  it('computes the frame the worker would, and refuses bad input with a message instead of throwing', () => {
    const local = createLocalCompute();
    expect(frame(local.compute(params, 7)).id).toBe(7);
    const refused = local.compute({ ...params, scheme: { family: 'bspline', N: 2.5, M: 2 } }, 8);
    expect(refused.type).toBe('error');
  });
});
