/** Longest an idle callback may wait: a busy page still gets its writes and panels. */
const IDLE_TIMEOUT_MS = 100;

/**
 * Runs `callback` in the next idle period of the page, within `timeoutMs` (requestIdleCallback; where a
 * browser lacks it, a timer). Returns a function that cancels it.
 */
export function whenIdle(callback: () => void, timeoutMs = IDLE_TIMEOUT_MS): () => void {
  if (typeof requestIdleCallback === 'function') {
    const handle = requestIdleCallback(() => callback(), { timeout: timeoutMs });
    return () => cancelIdleCallback(handle);
  }
  const handle = setTimeout(callback, Math.min(timeoutMs, 50));
  return () => clearTimeout(handle);
}
