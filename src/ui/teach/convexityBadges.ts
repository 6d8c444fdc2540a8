import { select } from 'd3-selection';
import { turning, type Turning } from '../../core/index';
import type { AppState } from '../../state/types';
import type { FrameResult } from '../../worker/protocol';
import { setAttr, setText } from '../draw/domWrites';
import type { View } from '../view';

/** The badge text: convexity for a closed design, turning one way for an open one. */
export function convexityText(what: 'Polygon' | 'Curve', t: Turning, closed: boolean): string {
  if (closed) return `${what}: ${t.convex ? 'convex' : 'not convex'}`;
  return `${what}: ${t.oneWay ? 'turns one way only' : 'turns both ways'}`;
}

/** Two badges, for the control polygon and the limit curve (Pitolli §1: a convex polygon gives a convex curve). */
export function createConvexityBadges(container: HTMLElement): View {
  const section = select(container).append('section').attr('class', 'shape-section shape-convexity');
  section.append('h3').text('Convexity');
  const row = section.append('div').attr('class', 'shape-badges');
  const badge = (name: string) => row.append('span').attr('class', 'shape-badge').attr('role', 'status').attr('aria-label', name);
  const polygonBadge = badge('Polygon convexity');
  const curveBadge = badge('Curve convexity');
  const note = section.append('p').attr('class', 'shape-hint');
  let drawnFrame: FrameResult | null | undefined;
  let drawnClosed: boolean | undefined;
  let drawnPoints: AppState['design']['points'] | null = null;

  const show = (node: typeof polygonBadge, text: string, good: boolean | null) => {
    const element = node.node()!;
    setText(element, text);
    setAttr(element, 'data-verdict', good === null ? null : good ? 'yes' : 'no');
  };

  return {
    render(state: AppState, frame: FrameResult | null) {
      const { points, closed } = state.design;
      if (points !== drawnPoints || closed !== drawnClosed) {
        drawnPoints = points;
        const polygonTurning = turning(Float64Array.from(points.flat()), closed);
        show(polygonBadge, convexityText('Polygon', polygonTurning, closed), polygonTurning.convex);
      }
      if (frame !== drawnFrame || closed !== drawnClosed) {
        drawnFrame = frame;
        drawnClosed = closed;
        if (frame === null || frame.curve.length === 0) show(curveBadge, 'Curve: —', null);
        else {
          const t = turning(frame.curve, closed);
          show(curveBadge, convexityText('Curve', t, closed), t.convex);
        }
      }
      setText(note.node()!, closed
        ? 'A convex control polygon gives a convex curve; the converse need not hold.'
        : 'An open design: whether each bends only to the left or only to the right.');
    },
  };
}
