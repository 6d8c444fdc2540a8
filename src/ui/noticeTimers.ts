/** How long an info notice stays: long enough to be read twice; paused while it is pointed at or has focus. */
export const INFO_MS = 7000;

/**
 * The timers that take info notices away by themselves. They are paused while the pointer rests on a notice (the
 * notices let pointer events through, so this is read from the pointer's position, not from hover) or focus is in
 * one, and run on from where they stopped.
 */
export function createNoticeTimers(root: HTMLElement, expire: (id: number) => void, ms = INFO_MS) {
  const win = root.ownerDocument.defaultView!;
  const left = new Map<number, number>();
  const timers = new Map<number, ReturnType<typeof setTimeout>>();
  let started = 0;
  let paused = false;

  const start = (): void => {
    started = win.performance.now();
    for (const [id, remaining] of left) timers.set(id, setTimeout(() => expire(id), remaining));
  };
  const stop = (): void => {
    const spent = win.performance.now() - started;
    for (const [id, timer] of timers) {
      clearTimeout(timer);
      left.set(id, Math.max(0, left.get(id)! - spent));
    }
    timers.clear();
  };
  const setPaused = (on: boolean): void => {
    if (on === paused) return;
    paused = on;
    if (on) stop();
    else start();
  };
  const pointedAt = (event: PointerEvent): boolean =>
    [...root.querySelectorAll('.notice')].some((notice) => {
      const box = notice.getBoundingClientRect();
      return event.clientX >= box.left && event.clientX <= box.right && event.clientY >= box.top && event.clientY <= box.bottom;
    });
  const onMove = (event: PointerEvent): void => setPaused(pointedAt(event) || root.contains(root.ownerDocument.activeElement));
  root.addEventListener('focusin', () => setPaused(true));
  root.addEventListener('focusout', (event) => setPaused(event.relatedTarget instanceof Node && root.contains(event.relatedTarget)));
  let listening = false;
  const listen = (on: boolean): void => {
    if (on === listening) return;
    listening = on;
    if (on) win.addEventListener('pointermove', onMove, { passive: true });
    else win.removeEventListener('pointermove', onMove);
  };

  return {
    /** Keeps a timer for each of these ids (the info notices shown now) and drops the others'. */
    track(ids: readonly number[]): void {
      const live = new Set(ids);
      for (const id of [...left.keys()]) {
        if (live.has(id)) continue;
        clearTimeout(timers.get(id));
        timers.delete(id);
        left.delete(id);
      }
      for (const id of ids) {
        if (left.has(id)) continue;
        // A new timer starts whole; the others keep what they have left.
        if (!paused) stop();
        left.set(id, ms);
        if (!paused) start();
      }
      listen(left.size > 0);
      if (left.size === 0) paused = false;
    },
  };
}
