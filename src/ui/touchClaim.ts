/**
 * Keeps a one-finger touch that starts on a draggable part of an svg (`element` or inside it) from becoming a scroll. Chromium reads
 * `touch-action` on the outer <svg> only, not on its children, so `touch-action: none` on a handle does nothing: the
 * browser takes the finger for a scroll after a few moves and sends `pointercancel`. A cancelled `touchstart` keeps
 * the touch for the page's pointer events; the `touchmove`s are cancelled too while it lasts, in case the start
 * was not cancelable. Touches elsewhere keep the svg's own `touch-action`.
 */
export function claimTouch(element: SVGElement, claims: (target: EventTarget | null) => boolean, onSecondFinger?: (event: TouchEvent) => void): void {
  let claimed = false;
  element.addEventListener(
    'touchstart',
    (event: TouchEvent) => {
      // A second finger joins the first one's touch, still claimed; the caller may hand it to a pinch.
      if (event.touches.length === 1) claimed = claims(event.target);
      else if (claimed && event.touches.length === 2) onSecondFinger?.(event);
      if (claimed && event.cancelable) event.preventDefault();
    },
    { passive: false },
  );
  element.addEventListener(
    'touchmove',
    (event: TouchEvent) => {
      if (claimed && event.cancelable) event.preventDefault();
    },
    { passive: false },
  );
  const release = (event: TouchEvent): void => {
    if (event.touches.length === 0) claimed = false;
  };
  element.addEventListener('touchend', release);
  element.addEventListener('touchcancel', release);
}
