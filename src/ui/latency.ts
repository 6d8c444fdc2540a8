/**
 * Input-to-paint timing. Each input's start (its event's timeStamp, or that of the pointer or key event it came
 * from: ui/inputOrigin.ts) is held until the animation frame that draws its result; the measure ends at the next requestAnimationFrame after that draw, which runs once the drawn frame
 * has been produced (a posted message or a worker reply would not do: Chromium holds those after an input).
 * Each performance.measure('ripplet:input-to-paint') carries in its detail how many frames the input waited:
 * the frames that began after it and before the one that drew it (0: drawn in the first frame after it).
 */
export interface LatencyProbe {
  /** An input arrived; it will be covered by the next request. */
  input(timeStamp: number): void;
  /** A request was sent: the inputs so far are waiting for its frame. */
  requested(id: number): void;
  /** An animation frame began (its requestAnimationFrame time); every drawing frame tells it first. */
  frame(time: number): void;
  /** The frame of request `id` (or no request: pass null) has been drawn in this animation frame. */
  drawn(id: number | null): void;
}

export interface LatencyDetail {
  readonly framesWaited: number;
}

interface Pending {
  readonly start: number;
  /** Frames seen when the input arrived. */
  readonly frames: number;
}

export function createLatencyProbe(
  now: () => number = () => performance.now(),
  nextFrame: (callback: (time: number) => void) => void = (callback) => requestAnimationFrame(callback),
): LatencyProbe {
  let unsent: Pending[] = [];
  const waiting = new Map<number, Pending[]>();
  let frames = 0;
  let lastFrameTime = Number.NaN;
  let counting = false;
  let toMeasure: { pending: Pending; framesWaited: number }[] = [];
  let endScheduled = false;

  const frame = (time: number): void => {
    if (time === lastFrameTime) return;
    lastFrameTime = time;
    frames++;
  };
  // While an input waits, every frame is counted, whether or not the app draws in it.
  const count = (time: number): void => {
    frame(time);
    counting = unsent.length > 0 || waiting.size > 0;
    if (counting) nextFrame(count);
  };
  const end = (): void => {
    endScheduled = false;
    const at = now();
    for (const { pending, framesWaited } of toMeasure) {
      const detail: LatencyDetail = { framesWaited };
      performance.measure('ripplet:input-to-paint', { start: pending.start, end: at, detail });
    }
    toMeasure = [];
  };

  return {
    input(timeStamp) {
      unsent.push({ start: timeStamp, frames });
      if (!counting) {
        counting = true;
        nextFrame(count);
      }
    },
    requested(id) {
      if (unsent.length === 0) return;
      waiting.set(id, unsent);
      unsent = [];
    },
    frame,
    drawn(id) {
      const covered: Pending[] = [];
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
      // For traces: the frame that drew these inputs' result (npm run bench reads it beside the probe).
      performance.mark('ripplet:drawn');
      // This frame is number `frames`; the first after an input is one past the frames seen when it came.
      for (const pending of covered) toMeasure.push({ pending, framesWaited: Math.max(0, frames - pending.frames - 1) });
      if (!endScheduled) {
        endScheduled = true;
        nextFrame(end);
      }
    },
  };
}
