import { describe, expect, it } from 'vitest';
import type { Scheme } from '../../../src/schemes/index';
import { createLocalCompute, frameValues, SYNC_ALWAYS_VALUES, SYNC_MS, SYNC_VALUES } from '../../../src/worker/localCompute';
import type { FrameResult } from '../../../src/worker/protocol';
import { frame } from './computeFixtures';
import { frameRequest } from './fixtures';

const { type: _type, id: _id, ...params } = frameRequest(1);
/** A frame over SYNC_ALWAYS_VALUES values yet within SYNC_VALUES: the recent compute rate decides. */
const large = { ...params, level: 13 };

/** A frame of `scheme` as if it had taken `ms` to compute, `schemeMs` of them on its mask, properties and φ. */
function timed(scheme: Scheme, ms: number, schemeMs = 0): FrameResult {
  const local = createLocalCompute();
  return { ...frame(local.compute({ ...params, scheme }, 1)), computeMs: ms, schemeMs };
}

describe('LocalCompute', () => {
  it('fits a small frame while it knows no compute rate, and never a frame over SYNC_VALUES values', () => {
    const local = createLocalCompute();
    expect(frameValues(params)).toBeLessThan(SYNC_ALWAYS_VALUES);
    expect(local.fits(params)).toBe(true);
    expect(local.fits(large)).toBe(true);
    expect(local.fits({ ...params, level: 20 })).toBe(false);
  });

  it('computes a frame of at most SYNC_ALWAYS_VALUES values here, however slow the recent frames were', () => {
    const local = createLocalCompute();
    for (let i = 0; i < 5; i++) local.learn(timed(params.scheme, 100 * SYNC_MS));
    expect(local.fits(params)).toBe(true);
  });

  it('sends a larger frame to the worker once the recent frames say it would take longer than SYNC_MS', () => {
    const local = createLocalCompute();
    expect(frameValues(large)).toBeGreaterThan(SYNC_ALWAYS_VALUES);
    expect(frameValues(large)).toBeLessThanOrEqual(SYNC_VALUES);
    for (let i = 0; i < 5; i++) local.learn(timed(params.scheme, 100 * SYNC_MS));
    expect(local.fits(large)).toBe(false);
  });

  it('learns from frames that made a new scheme (a change of N) by their curve time, not their mask and φ time', () => {
    const slowScheme = createLocalCompute();
    for (let N = 2; N < 8; N++) slowScheme.learn(timed({ family: 'bspline', N, M: 2 }, 100 * SYNC_MS, 100 * SYNC_MS));
    expect(slowScheme.fits(large)).toBe(true);
    const slowCurve = createLocalCompute();
    for (let N = 2; N < 8; N++) slowCurve.learn(timed({ family: 'bspline', N, M: 2 }, 100 * SYNC_MS, 0));
    expect(slowCurve.fits(large)).toBe(false);
  });

  it('keeps the budget through one slow frame among fast ones (a first run of a kernel, a pre-emption)', () => {
    const local = createLocalCompute();
    for (let i = 0; i < 4; i++) local.learn(timed(params.scheme, 0));
    local.learn(timed(params.scheme, 100 * SYNC_MS));
    expect(local.fits(large)).toBe(true);
  });

  it('computes the frame the worker would, and refuses bad input with a message instead of throwing', () => {
    const local = createLocalCompute();
    expect(frame(local.compute(params, 7)).id).toBe(7);
    const refused = local.compute({ ...params, scheme: { family: 'bspline', N: 2.5, M: 2 } }, 8);
    expect(refused.type).toBe('error');
  });
});
