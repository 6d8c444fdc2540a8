import { select } from 'd3-selection';
import { zoom, zoomIdentity, type D3ZoomEvent } from 'd3-zoom';
import { SCALE_EXTENT, type ViewTransform } from './viewTransform';

export interface ZoomOptions {
  /** The svg's size in pixels now, for d3-zoom's extent. */
  extent(): [number, number];
  /** Whether an event may start a pan or a zoom. */
  filter(event: MouseEvent | WheelEvent | TouchEvent): boolean;
  onZoom(t: ViewTransform, byUser: boolean): void;
  onEnd(t: ViewTransform, byUser: boolean): void;
}

export interface ZoomBehavior {
  /** Jump to a transform (no animation): reported to onZoom and onEnd with byUser false. */
  setTransform(t: ViewTransform): void;
}

const toView = (event: D3ZoomEvent<SVGSVGElement, unknown>): ViewTransform => {
  const { k, x, y } = event.transform;
  return { k, x, y };
};

const zoomOf = (t: ViewTransform) => zoomIdentity.translate(t.x, t.y).scale(t.k);

/** d3-zoom on the svg, starting at `initial` without a word to the listeners; double-click is left to the editor. */
export function attachZoom(svg: SVGSVGElement, initial: ViewTransform, options: ZoomOptions): ZoomBehavior {
  const behavior = zoom<SVGSVGElement, unknown>()
    .scaleExtent([SCALE_EXTENT[0], SCALE_EXTENT[1]])
    .extent(() => [[0, 0], options.extent()])
    .filter(options.filter);
  const selection = select(svg);
  selection.call(behavior).on('dblclick.zoom', null);
  behavior.transform(selection, zoomOf(initial));
  behavior
    .on('zoom', (event: D3ZoomEvent<SVGSVGElement, unknown>) => options.onZoom(toView(event), event.sourceEvent != null))
    .on('end', (event: D3ZoomEvent<SVGSVGElement, unknown>) => options.onEnd(toView(event), event.sourceEvent != null));
  return { setTransform: (t) => behavior.transform(selection, zoomOf(t)) };
}
