import { zoomChunk } from '../lazy/chunks';
import { loadErrorText } from '../lazy/loadError';
import type { ViewTransform } from './viewTransform';
import type { ZoomBehavior } from './zoomBehavior';
import { t } from '../../i18n/catalog';

/** Pan and zoom of the editor, kept by d3-zoom on the svg element: view state, not design state. */
export interface Viewport {
  transform(): ViewTransform;
  /** Jump to a transform (no animation); reported to onChange with byUser false. */
  setTransform(t: ViewTransform): void;
  /** The svg's size in pixels, for d3-zoom's extent. */
  resize(width: number, height: number): void;
}

export interface ViewportOptions {
  /** Every change of transform; byUser is true for wheel, drag and pinch. */
  onChange(t: ViewTransform, byUser: boolean): void;
  /** The end of a change (for wheel zoom, once the wheel has rested). */
  onEnd(t: ViewTransform, byUser: boolean): void;
  /** Whether a press on this target may start a pan; false keeps handles for the drag tool. */
  canPan(target: EventTarget | null): boolean;
  /** Told when the code for pan and zoom could not be loaded. */
  onLoadError?(text: string): void;
}

const isTouch = (event: Event): event is TouchEvent => typeof TouchEvent !== 'undefined' && event instanceof TouchEvent;

/**
 * Wheel, a mouse drag on empty space and a two-finger pinch pan and zoom the svg; double-click is left to the editor.
 * d3-zoom arrives in a chunk of its own, asked for at once: the first frame is drawn without waiting for it, from
 * the transform kept here, which the behaviour takes over when it comes.
 */
export function createViewport(svg: SVGSVGElement, options: ViewportOptions): Viewport {
  let width = 1;
  let height = 1;
  let current: ViewTransform = { k: 1, x: 0, y: 0 };
  let behavior: ZoomBehavior | null = null;
  const onZoom = (t: ViewTransform, byUser: boolean): void => {
    current = t;
    options.onChange(t, byUser);
  };
  zoomChunk.load().then(
    ({ attachZoom }) => {
      behavior = attachZoom(svg, current, {
        extent: () => [width, height],
        filter(event) {
          if (event.type === 'wheel') return true;
          // One finger on the background scrolls the page (the svg's touch-action is pan-x pan-y); two pan and zoom.
          if (isTouch(event)) return event.touches.length >= 2;
          return !event.ctrlKey && !(event instanceof MouseEvent && event.button) && options.canPan(event.target);
        },
        onZoom,
        onEnd: options.onEnd,
      });
    },
    (error: unknown) => options.onLoadError?.(loadErrorText(t('editor.panZoom'), error)),
  );
  return {
    transform: () => current,
    setTransform(t) {
      if (behavior !== null) return behavior.setTransform(t);
      onZoom(t, false);
      options.onEnd(t, false);
    },
    resize(w, h) {
      width = Math.max(1, w);
      height = Math.max(1, h);
    },
  };
}
