/**
 * When the user's input behind an event happened. A slider's 'input' event and a selector's 'change' are
 * fired by the browser while it handles a pointer move or a key press, and their own timeStamp is the time
 * they were fired: after the pointer move had waited for its animation frame. Input-to-paint timing starts at
 * that pointer or key event instead, as it does for a drag.
 */
export type InputOrigin = (event: Event) => number;

/** Events that derived events ('input', 'change', 'click') come from. */
const SOURCES = ['pointerdown', 'pointermove', 'pointerup', 'keydown'] as const;

/** An event further back than this is not the source of the one at hand. */
const MAX_GAP_MS = 100;

/** Listens at the capture phase of `target` (the window) for the pointer and key events that others come from. */
export function createInputOrigin(target: EventTarget): InputOrigin {
  let source: number | null = null;
  for (const type of SOURCES) {
    target.addEventListener(type, (event) => (source = event.timeStamp), { capture: true, passive: true });
  }
  return (event) => {
    const own = event.timeStamp;
    const from = source;
    source = null;
    if (SOURCES.includes(event.type as (typeof SOURCES)[number])) return own;
    return from !== null && from <= own && own - from <= MAX_GAP_MS ? from : own;
  };
}
