import { select } from 'd3-selection';
import { turning, type Turning } from '../../core/index';
import type { AppState } from '../../state/types';
import type { FrameResult } from '../../worker/protocol';
import { setAttr, setText } from '../draw/domWrites';
import { dotsPath } from '../editor/paths';
import { limitKind } from '../format/limitKind';
import { curveVerdict } from '../format/verdict';
import type { View } from '../view';
import type { TeachContext } from './context';
import { curveShape } from './curveShape';
import { t } from '../../i18n/catalog';

/** The badge text: convexity for a closed design, turning one way for an open one. */
export function convexityText(what: 'polygon' | 'curve', turning: Turning, closed: boolean): string {
  const name = what === 'polygon' ? t('teach.convexityBadges.polygon') : t('teach.convexityBadges.curve');
  if (closed) return `${name}: ${turning.convex ? t('teach.convexityBadges.convex') : t('teach.convexityBadges.notConvex')}`;
  return `${name}: ${turning.oneWay ? t('teach.convexityBadges.turnsOneWayOnly') : t('teach.convexityBadges.turnsBothWays')}`;
}

/**
 * Two badges, for the control polygon and the limit curve, and under them the verdict: a convex polygon gives a
 * convex curve where Pitolli §1 proves it, and otherwise what this polygon shows, with the places where the curve
 * turns against it marked on the editor.
 */
export function createConvexityBadges(container: HTMLElement, context: TeachContext): View {
  const section = select(container).append('section').attr('class', 'shape-section shape-convexity');
  section.append('h3').text(t('teach.convexityBadges.convexity'));
  const row = section.append('div').attr('class', 'shape-badges');
  const badge = (name: string) => row.append('span').attr('class', 'shape-badge').attr('role', 'status').attr('aria-label', name);
  const polygonBadge = badge(t('teach.convexityBadges.polygonConvexity'));
  const curveBadge = badge(t('teach.convexityBadges.curveConvexity'));
  const note = section.append('p').attr('class', 'shape-hint shape-verdict');
  const marks = select(context.editor.dataLayer('lost', 'over')).append('path').attr('class', 'lost-marks').attr('vector-effect', 'non-scaling-stroke');
  const [noteNode, marksNode] = [note.node()!, marks.node()!];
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
        const polygonTurning = turning(Float64Array.from(points.flat()), closed);
        show(polygonBadge, convexityText('polygon', polygonTurning, closed), polygonTurning.convex);
      }
      if (frame === drawnFrame && closed === drawnClosed && points === drawnPoints) return;
      drawnFrame = frame;
      drawnClosed = closed;
      drawnPoints = points;
      const continuous = frame !== null && limitKind(frame.info) === 'continuous';
      const check = continuous ? curveShape(points, frame.curve, closed) : null;
      if (frame === null || frame.curve.length === 0) show(curveBadge, t('teach.convexityBadges.curveUnknown'), null);
      else if (!continuous) show(curveBadge, t('teach.convexityBadges.curveNotContinuous'), false);
      else {
        // The check turned the curve already: the badge says what it found.
        const curveTurning = check?.limit ?? turning(frame.curve, closed);
        show(curveBadge, convexityText('curve', curveTurning, closed), curveTurning.convex);
      }
      const verdict = frame === null ? null : curveVerdict(frame.info, check);
      setText(noteNode, verdict === null ? '' : `${verdict.text.charAt(0).toUpperCase()}${verdict.text.slice(1)}.`);
      setAttr(noteNode, 'data-outcome', verdict?.outcome ?? null);
      const sites = check?.sites ?? [];
      const at = new Float64Array(sites.length * 2);
      sites.forEach((i, k) => {
        at[2 * k] = frame!.curve[2 * i]!;
        at[2 * k + 1] = frame!.curve[2 * i + 1]!;
      });
      setAttr(marksNode, 'd', dotsPath(at));
    },
  };
}
