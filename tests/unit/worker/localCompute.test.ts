import { describe, expect, it } from 'vitest';
import type { MaskSource } from '../../../src/core/index';
import { createLocalCompute, frameValues, SYNC_MS, SYNC_VALUES } from '../../../src/worker/localCompute';
import type { FrameResult } from '../../../src/worker/protocol';
import { frame } from './computeFixtures';
import { frameRequest } from './fixtures';

const { type: _type, id: _id, ...params } = frameRequest(1);

/** A frame of `scheme` as if it had taken `ms` to compute. */
function timed(scheme: MaskSource, ms: number): FrameResult {
  const local = createLocalCompute();
  return { ...frame(local.compute({ ...params, scheme }, 1)), computeMs: ms };
}

describe('LocalCompute', () => {
  it('fits a small frame while it knows no compute rate, and never a frame over SYNC_VALUES values', () => {
    const local = createLocalCompute();
    expect(frameValues(params)).toBeLessThan(SYNC_VALUES);
    expect(local.fits(params)).toBe(true);
    expect(local.fits({ ...params, level: 20 })).toBe(false);
  });

  it('sends a frame to the worker once frames of the same scheme have taken longer than SYNC_MS', () => {
    const local = createLocalCompute();
    for (let i = 0; i < 4; i++) local.learn(timed(params.scheme, 100 * SYNC_MS));
    expect(local.fits(params)).toBe(false);
  });

  it('does not learn the rate from frames that made a new scheme (a change of N): they also made its mask and φ', () => {
    const local = createLocalCompute();
    for (let N = 2; N < 8; N++) local.learn(timed({ family: 'bspline', N, M: 2 }, 100 * SYNC_MS));
    expect(local.fits(params)).toBe(true);
  });

  it('computes the frame the worker would, and refuses bad input with a message instead of throwing', () => {
    const local = createLocalCompute();
    expect(frame(local.compute(params, 7)).id).toBe(7);
    const refused = local.compute({ ...params, scheme: { family: 'bspline', N: 2.5, M: 2 } }, 8);
    expect(refused.type).toBe('error');
  });
});
