import type { Selection } from 'd3-selection';
import type { Point } from '../../state/types';
import { setAttr } from '../draw/domWrites';
import { handleLabel } from './handleLabel';
import type { ViewTransform } from './viewTransform';

export type HandleLayer = Selection<SVGGElement, unknown, null, undefined>;

const DOT_RADIUS = 5;
const RING_RADIUS = 9;
const HIT_RADIUS = 14;

/** The handles of the control points, drawn so that a frame writes only the attributes that changed. */
export interface Handles {
  /** One focusable handle per point at its screen position, the selected one marked. */
  draw(points: readonly Point[], selected: number | null, t: ViewTransform): void;
  /** Moves the handles to their points' screen positions after a pan or zoom. */
  position(t: ViewTransform): void;
  /** The handle elements, in point order. */
  nodes(): readonly SVGGElement[];
}

/**
 * One focusable handle per control point, in screen space. Nodes are kept by index, so a re-render
 * reuses them and keeps focus; DOM order is point order, which is the tab order. Dragging one point
 * of 400 rewrites one transform: the screen positions last written are remembered.
 */
export function createHandles(layer: HandleLayer): Handles {
  let nodes: SVGGElement[] = [];
  let points: readonly Point[] = [];
  let selected: number | null = null;
  let transform: ViewTransform | null = null;
  // Screen x, y last written per handle (NaN: not yet).
  let written = new Float64Array(0);

  const resize = (count: number): void => {
    const joined = layer
      .selectAll<SVGGElement, number>('g.handle')
      .data(Array.from({ length: count }, (_, i) => i), (i) => String(i))
      .join((enter) => {
        const handle = enter
          .append('g')
          .attr('class', 'handle')
          .attr('tabindex', 0)
          .attr('role', 'button')
          .attr('data-index', (i) => i)
          .attr('aria-pressed', 'false');
        handle.append('circle').attr('class', 'hit').attr('r', HIT_RADIUS);
        handle.append('circle').attr('class', 'ring').attr('r', RING_RADIUS);
        handle.append('circle').attr('class', 'dot').attr('r', DOT_RADIUS);
        return handle;
      });
    nodes = joined.nodes();
    const next = new Float64Array(2 * count).fill(Number.NaN);
    next.set(written.subarray(0, Math.min(written.length, next.length)));
    written = next;
  };

  const mark = (index: number | null, on: boolean): void => {
    const node = index === null ? undefined : nodes[index];
    if (node === undefined) return;
    setAttr(node, 'aria-pressed', String(on));
    node.classList.toggle('selected', on);
  };

  const place = (t: ViewTransform): void => {
    for (let i = 0; i < nodes.length; i++) {
      const p = points[i]!;
      const x = t.x + t.k * p[0];
      const y = t.y - t.k * p[1];
      if (x === written[2 * i] && y === written[2 * i + 1]) continue;
      written[2 * i] = x;
      written[2 * i + 1] = y;
      nodes[i]!.setAttribute('transform', `translate(${x},${y})`);
    }
    transform = t;
  };

  return {
    draw(nextPoints, nextSelected, t) {
      const grew = nextPoints.length !== nodes.length;
      if (grew) resize(nextPoints.length);
      if (grew || nextSelected !== selected) {
        mark(selected, false);
        mark(nextSelected, true);
        selected = nextSelected;
      }
      if (grew || nextPoints !== points || t !== transform) {
        for (let i = 0; i < nodes.length; i++) {
          if (grew || nextPoints[i] !== points[i]) setAttr(nodes[i]!, 'aria-label', handleLabel(i, nextPoints[i]!));
        }
        points = nextPoints;
        place(t);
      }
    },
    position(t) {
      place(t);
    },
    nodes: () => nodes,
  };
}

/** The handle element an event target lies in, or null. */
export function handleOf(target: EventTarget | null): SVGGElement | null {
  return target instanceof Element ? target.closest<SVGGElement>('g.handle') : null;
}

/** The control-point index a handle element stands for. */
export function handleIndex(handle: SVGGElement): number {
  return Number(handle.getAttribute('data-index'));
}
