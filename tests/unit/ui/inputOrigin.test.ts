import { describe, expect, it } from 'vitest';
import { createInputOrigin } from '../../../src/ui/inputOrigin';

/** An event with a given type and timeStamp, as the browser would pass it. */
function stamped(type: string, timeStamp: number): Event {
  const event = new Event(type);
  Object.defineProperty(event, 'timeStamp', { value: timeStamp });
  return event;
}

describe('createInputOrigin(target)', () => {
  it("times a slider's input event from the pointer move it came from", () => {
    const target = new EventTarget();
    const origin = createInputOrigin(target);
    target.dispatchEvent(stamped('pointermove', 100));
    expect(origin(stamped('input', 114))).toBe(100);
  });

  it('times a key press on a slider from the keydown', () => {
    const target = new EventTarget();
    const origin = createInputOrigin(target);
    target.dispatchEvent(stamped('keydown', 50));
    expect(origin(stamped('input', 50.5))).toBe(50);
  });

  it('uses a source once: the next derived event without a new source keeps its own time', () => {
    const target = new EventTarget();
    const origin = createInputOrigin(target);
    target.dispatchEvent(stamped('keydown', 50));
    origin(stamped('input', 51));
    expect(origin(stamped('change', 60))).toBe(60);
  });

  it('keeps the time of a pointer or key event itself, and ignores a source from long before or after', () => {
    const target = new EventTarget();
    const origin = createInputOrigin(target);
    target.dispatchEvent(stamped('pointerdown', 10));
    expect(origin(stamped('pointermove', 12))).toBe(12);
    target.dispatchEvent(stamped('keydown', 10));
    expect(origin(stamped('input', 400))).toBe(400);
    target.dispatchEvent(stamped('keydown', 500));
    expect(origin(stamped('input', 480))).toBe(480);
  });
});
