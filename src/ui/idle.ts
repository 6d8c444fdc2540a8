/** Longest an idle callback may wait: a busy page still gets its writes and panels. */
const IDLE_TIMEOUT_MS = 100;

/** What an idle callback is told: the time left before the next frame is due, and whether it ran on its timeout. */
export interface IdleTime {
  timeRemaining(): number;
  readonly didTimeout: boolean;
}

/**
 * Runs `callback` in the next idle period of the page, within `timeoutMs` (requestIdleCallback; where a
 * browser lacks it, a timer that reports no time to spare). Returns a function that cancels it.
 */
export function whenIdle(callback: (idle: IdleTime) => void, timeoutMs = IDLE_TIMEOUT_MS): () => void {
  if (typeof requestIdleCallback === 'function') {
    const handle = requestIdleCallback((deadline) => callback(deadline), { timeout: timeoutMs });
    return () => cancelIdleCallback(handle);
  }
  const handle = setTimeout(() => callback({ timeRemaining: () => 0, didTimeout: true }), Math.min(timeoutMs, 50));
  return () => clearTimeout(handle);
}

/** Idle time that only an idle period with no frame due gives (Chromium's such periods last up to 50 ms). */
const QUIET_MS = 20;

/**
 * Runs `callback` in the first idle period with at least QUIET_MS to spare, which comes once no frame is due,
 * or at `timeoutMs` at the latest: for work that would hold up a frame if it ran between two.
 */
export function whenQuiet(callback: () => void, timeoutMs: number): void {
  const until = performance.now() + timeoutMs;
  const attempt = (idle: IdleTime): void => {
    if (idle.didTimeout || idle.timeRemaining() >= QUIET_MS || performance.now() >= until) callback();
    else whenIdle(attempt, Math.max(1, until - performance.now()));
  };
  whenIdle(attempt, timeoutMs);
}
