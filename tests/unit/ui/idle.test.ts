import { afterEach, describe, expect, it, vi } from 'vitest';
import { whenQuiet } from '../../../src/ui/idle';

/** A requestIdleCallback that hands out the idle periods the test gives it, in order. */
function idlePeriods(remaining: readonly number[]) {
  const asked: ((deadline: IdleDeadline) => void)[] = [];
  vi.stubGlobal('requestIdleCallback', (callback: (deadline: IdleDeadline) => void) => asked.push(callback));
  vi.stubGlobal('cancelIdleCallback', () => undefined);
  let next = 0;
  return {
    /** Runs the waiting callback in the next idle period; false when none waits. */
    step(): boolean {
      const callback = asked.shift();
      if (!callback) return false;
      const ms = remaining[next++] ?? 50;
      callback({ timeRemaining: () => ms, didTimeout: false });
      return true;
    },
  };
}

afterEach(() => vi.unstubAllGlobals());

describe('whenQuiet(callback, timeoutMs)', () => {
  it('passes over idle periods between two frames and runs in the first with no frame due', () => {
    const periods = idlePeriods([6, 12, 3, 45]);
    const run = vi.fn();
    whenQuiet(run, 1000);
    for (let i = 0; i < 3; i++) periods.step();
    expect(run).not.toHaveBeenCalled();
    periods.step();
    expect(run).toHaveBeenCalledTimes(1);
    expect(periods.step()).toBe(false);
  });

  it('runs on its time-out even if no quiet period ever comes', () => {
    const periods = idlePeriods([1, 1, 1]);
    const run = vi.fn();
    const start = performance.now();
    whenQuiet(run, 1000);
    periods.step();
    expect(run).not.toHaveBeenCalled();
    vi.spyOn(performance, 'now').mockImplementation(() => start + 1001);
    periods.step();
    expect(run).toHaveBeenCalledTimes(1);
    vi.restoreAllMocks();
  });
});
