import { select } from 'd3-selection';
import { zoom, zoomIdentity, type D3ZoomEvent } from 'd3-zoom';
import { SCALE_EXTENT, type ViewTransform } from './viewTransform';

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
}

const isTouch = (event: Event): event is TouchEvent => typeof TouchEvent !== 'undefined' && event instanceof TouchEvent;

/** Wheel, a mouse drag on empty space and a two-finger pinch pan and zoom the svg; double-click is left to the editor. */
export function createViewport(svg: SVGSVGElement, options: ViewportOptions): Viewport {
  let width = 1;
  let height = 1;
  let current: ViewTransform = { k: 1, x: 0, y: 0 };
  const toView = (event: D3ZoomEvent<SVGSVGElement, unknown>): ViewTransform => {
    const { k, x, y } = event.transform;
    return { k, x, y };
  };
  const behavior = zoom<SVGSVGElement, unknown>()
    .scaleExtent([SCALE_EXTENT[0], SCALE_EXTENT[1]])
    .extent(() => [[0, 0], [width, height]])
    .filter((event: MouseEvent | WheelEvent | TouchEvent) => {
      if (event.type === 'wheel') return true;
      // One finger on the background scrolls the page (the svg's touch-action is pan-x pan-y); two pan and zoom.
      if (isTouch(event)) return event.touches.length >= 2;
      return !event.ctrlKey && !(event instanceof MouseEvent && event.button) && options.canPan(event.target);
    })
    .on('zoom', (event: D3ZoomEvent<SVGSVGElement, unknown>) => {
      current = toView(event);
      options.onChange(current, event.sourceEvent != null);
    })
    .on('end', (event: D3ZoomEvent<SVGSVGElement, unknown>) => {
      options.onEnd(toView(event), event.sourceEvent != null);
    });
  const selection = select(svg);
  selection.call(behavior).on('dblclick.zoom', null);
  return {
    transform: () => current,
    setTransform(t) {
      behavior.transform(selection, zoomIdentity.translate(t.x, t.y).scale(t.k));
    },
    resize(w, h) {
      width = Math.max(1, w);
      height = Math.max(1, h);
    },
  };
}
