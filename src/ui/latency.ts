/**
 * Input-to-paint timing: each input's event.timeStamp is held until the frame that drew its result
 * has been painted, then recorded as performance.measure('ripplet:input-to-paint').
 */
export interface LatencyProbe {
  /** An input arrived; it will be covered by the next request. */
  input(timeStamp: number): void;
  /** A request was sent: the inputs so far are waiting for its frame. */
  requested(id: number): void;
  /** The frame of request `id` (or no request: pass null) has been drawn in this animation frame. */
  drawn(id: number | null): void;
}

export function createLatencyProbe(now: () => number = () => performance.now()): LatencyProbe {
  let unsent: number[] = [];
  const waiting = new Map<number, number[]>();
  const channel = new MessageChannel();
  let toMeasure: number[] = [];
  // A message posted from inside requestAnimationFrame runs after that frame is painted.
  channel.port1.onmessage = () => {
    const end = now();
    for (const start of toMeasure) {
      performance.measure('ripplet:input-to-paint', { start, end });
    }
    toMeasure = [];
  };
  return {
    input(timeStamp) {
      unsent.push(timeStamp);
    },
    requested(id) {
      if (unsent.length === 0) return;
      waiting.set(id, unsent);
      unsent = [];
    },
    drawn(id) {
      const covered: number[] = [];
      for (const [key, stamps] of waiting) {
        if (id !== null && key <= id) {
          covered.push(...stamps);
          waiting.delete(key);
        }
      }
      if (id === null || waiting.size === 0) {
        covered.push(...unsent);
        unsent = [];
      }
      if (covered.length === 0) return;
      toMeasure.push(...covered);
      channel.port2.postMessage(0);
    },
  };
}
