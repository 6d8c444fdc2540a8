import type { Selection } from 'd3-selection';
import type { Point } from '../../state/types';
import { setAttr } from '../draw/domWrites';
import { handleLabel } from './handleLabel';
import type { ViewTransform } from './viewTransform';

export type HandleLayer = Selection<SVGGElement, unknown, null, undefined>;

// The sizes of the selected dot, the focus ring and the hit circle; the other dots are sized by their strokes
// (editor.css), so that a stylesheet can enlarge them all (present mode).
const DOT_RADIUS = 5;
const RING_RADIUS = 9;
const HIT_RADIUS = 14;

/** The handles of the control points, drawn so that a frame writes only what changed. */
export interface Handles {
  /** One focusable handle per point at its screen position, the selected one marked. */
  draw(points: readonly Point[], selected: number | null, t: ViewTransform): void;
  /** Moves the handles to their points' screen positions after a pan or zoom. */
  position(t: ViewTransform): void;
  /** The handle elements, in point order. */
  nodes(): readonly SVGCircleElement[];
}

/** One dot as a path: a subpath of length zero, which a round line cap draws as a disc. */
const dot = (x: number, y: number): string => `M${x},${y}h0`;

/**
 * The handles as one layer, with no transform per handle: every dot is drawn by one path (its edge) over
 * another (its fill), and each point
 * has one transparent circle, positioned by cx and cy, that takes the pointer (larger than the dot) and the
 * keyboard focus (DOM order is point order, the tab order). The selected dot and the focus ring are one element
 * each. Dragging one point of 400 moves one circle and rewrites the one path of dots.
 */
export function createHandles(layer: HandleLayer): Handles {
  const ownerDocument = layer.node()!.ownerDocument;
  const element = <K extends keyof SVGElementTagNameMap>(name: K, className: string): SVGElementTagNameMap[K] => {
    const node = ownerDocument.createElementNS('http://www.w3.org/2000/svg', name);
    node.setAttribute('class', className);
    layer.node()!.append(node);
    return node;
  };
  const edges = element('path', 'handle-dots handle-dots-edge');
  const fills = element('path', 'handle-dots handle-dots-fill');
  const selectedDot = element('circle', 'handle-selected');
  selectedDot.setAttribute('r', String(DOT_RADIUS));
  const ring = element('circle', 'handle-ring');
  ring.setAttribute('r', String(RING_RADIUS));
  let nodes: SVGCircleElement[] = [];
  let points: readonly Point[] = [];
  let selected: number | null = null;
  let transform: ViewTransform | null = null;
  let focused: SVGCircleElement | null = null;
  // Screen x, y per point as last placed.
  let screen = new Float64Array(0);

  const resize = (count: number): void => {
    const joined = layer
      .selectAll<SVGCircleElement, number>('circle.handle')
      .data(Array.from({ length: count }, (_, i) => i), (i) => String(i))
      .join((enter) =>
        enter
          .append('circle')
          .attr('class', 'handle')
          .attr('r', HIT_RADIUS)
          .attr('tabindex', 0)
          .attr('role', 'button')
          .attr('data-index', (i) => i)
          .attr('aria-pressed', 'false'),
      );
    nodes = joined.nodes();
    const next = new Float64Array(2 * count).fill(Number.NaN);
    next.set(screen.subarray(0, Math.min(screen.length, next.length)));
    screen = next;
  };

  const mark = (index: number | null, on: boolean): void => {
    const node = index === null ? undefined : nodes[index];
    if (node === undefined) return;
    setAttr(node, 'aria-pressed', String(on));
    node.classList.toggle('selected', on);
  };

  /** Puts a mark (the selected dot, the focus ring) on point `index`, or hides it. */
  const markAt = (mark: SVGCircleElement, index: number | null): void => {
    const shown = index !== null && index >= 0 && index < nodes.length;
    setAttr(mark, 'visibility', shown ? null : 'hidden');
    if (!shown) return;
    setAttr(mark, 'cx', String(screen[2 * index]));
    setAttr(mark, 'cy', String(screen[2 * index + 1]));
  };

  const placeMarks = (): void => {
    markAt(selectedDot, selected);
    const index = focused?.isConnected && focused.matches(':focus-visible') ? nodes.indexOf(focused) : null;
    markAt(ring, index);
  };

  const place = (t: ViewTransform): void => {
    let path = '';
    for (let i = 0; i < nodes.length; i++) {
      const p = points[i]!;
      const x = t.x + t.k * p[0];
      const y = t.y - t.k * p[1];
      if (i !== selected) path += dot(x, y);
      if (x === screen[2 * i] && y === screen[2 * i + 1]) continue;
      screen[2 * i] = x;
      screen[2 * i + 1] = y;
      nodes[i]!.setAttribute('cx', String(x));
      nodes[i]!.setAttribute('cy', String(y));
    }
    setAttr(edges, 'd', path);
    setAttr(fills, 'd', path);
    placeMarks();
    transform = t;
  };

  const layerNode = layer.node()!;
  // On the svg's container: Chrome makes an SVG element with focus listeners a tab stop of its own (an unnamed one).
  const focusRoot = layerNode.ownerSVGElement?.parentElement ?? layerNode;
  focusRoot.addEventListener('focusin', (event) => {
    focused = event.target instanceof SVGCircleElement && event.target.classList.contains('handle') ? event.target : null;
    placeMarks();
  });
  focusRoot.addEventListener('focusout', () => {
    focused = null;
    placeMarks();
  });

  return {
    draw(nextPoints, nextSelected, t) {
      const grew = nextPoints.length !== nodes.length;
      if (grew) resize(nextPoints.length);
      const reselected = grew || nextSelected !== selected;
      if (reselected) {
        mark(selected, false);
        mark(nextSelected, true);
        selected = nextSelected;
      }
      if (reselected || nextPoints !== points || t !== transform) {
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
export function handleOf(target: EventTarget | null): SVGCircleElement | null {
  return target instanceof Element ? target.closest<SVGCircleElement>('.handle') : null;
}

/** The control-point index a handle element stands for. */
export function handleIndex(handle: Element): number {
  return Number(handle.getAttribute('data-index'));
}
