import type { Selection } from 'd3-selection';
import type { Point } from '../../state/types';
import { toScreen, type ViewTransform } from './viewTransform';

export type HandleLayer = Selection<SVGGElement, unknown, null, undefined>;

const DOT_RADIUS = 5;
const RING_RADIUS = 9;
const HIT_RADIUS = 14;

function translate(t: ViewTransform, p: Point): string {
  const [x, y] = toScreen(t, p);
  return `translate(${x},${y})`;
}

/**
 * One focusable handle per control point, in screen space. The join is keyed by index, so a
 * re-render reuses the nodes and keeps focus; DOM order is point order, which is the tab order.
 */
export function joinHandles(layer: HandleLayer, points: readonly Point[], selected: number | null, t: ViewTransform): void {
  layer
    .selectAll<SVGGElement, Point>('g.handle')
    .data(points, (_d, i) => String(i))
    .join((enter) => {
      const handle = enter.append('g').attr('class', 'handle').attr('tabindex', 0).attr('role', 'button');
      handle.append('circle').attr('class', 'hit').attr('r', HIT_RADIUS);
      handle.append('circle').attr('class', 'ring').attr('r', RING_RADIUS);
      handle.append('circle').attr('class', 'dot').attr('r', DOT_RADIUS);
      return handle;
    })
    .attr('data-index', (_d, i) => i)
    .attr('aria-label', (_d, i) => `Control point ${i + 1}`)
    .attr('aria-pressed', (_d, i) => String(i === selected))
    .classed('selected', (_d, i) => i === selected)
    .attr('transform', (d) => translate(t, d));
}

/** Moves the handles to their points' screen positions after a pan or zoom. */
export function positionHandles(layer: HandleLayer, t: ViewTransform): void {
  layer.selectAll<SVGGElement, Point>('g.handle').attr('transform', (d) => translate(t, d));
}

/** The handle element an event target lies in, or null. */
export function handleOf(target: EventTarget | null): SVGGElement | null {
  return target instanceof Element ? target.closest<SVGGElement>('g.handle') : null;
}

/** The control-point index a handle element stands for. */
export function handleIndex(handle: SVGGElement): number {
  return Number(handle.getAttribute('data-index'));
}
