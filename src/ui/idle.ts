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
