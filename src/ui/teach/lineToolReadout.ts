import { select } from 'd3-selection';
import { crossingCounts, type CrossingCounts, type MaskInfo } from '../../core/index';
import type { AppState } from '../../state/types';
import type { FrameResult } from '../../worker/protocol';
import { setAttr, setText } from '../draw/domWrites';
import { crossingVerdict, type CrossingCheck } from '../format/verdict';
import type { View } from '../view';
import type { TeachContext } from './context';
import { t } from '../../i18n/catalog';

/** The sentence under the two counts: the counts, then what they show, "proven" only where a theorem applies (verdict.ts). */
export function crossingSentence(counts: CrossingCheck, info: MaskInfo): string {
  const times = (n: number) => t('teach.lineTool.times', { count: n });
  const both = t('teach.lineTool.crosses', { polygon: times(counts.polygon), curve: times(counts.curve) });
  const verdict = crossingVerdict(info, counts);
  // Where it is proven, more crossings on the curve can only be a frame drawn for the polygon before a drag step.
  if (verdict.outcome === 'proven' && counts.curve > counts.polygon) return t('teach.lineTool.waiting', { both });
  return `${both} ${verdict.text.charAt(0).toUpperCase()}${verdict.text.slice(1)}.`;
}

/**
 * The Line tool toggle, and how often the line crosses the polygon and the curve. A frame may
 * still be for the polygon before a drag step; when a variation diminishing scheme's counts say
 * otherwise, the last consistent pair stays on show until the new curve arrives.
 */
export function createLineToolReadout(container: HTMLElement, context: TeachContext): View {
  const section = select(container).append('section').attr('class', 'shape-section shape-crossings');
  section.append('h3').text(t('teach.lineToolReadout.crossingsWithALine'));
  const toggle = section.append('button').attr('type', 'button').attr('class', 'shape-toggle').text(t('teach.lineToolReadout.lineTool'));
  toggle.on('click', (event: MouseEvent) => {
    context.dispatch({ type: 'shape/setLineTool', on: !context.getState().teach.shape.lineTool }, event);
  });
  const hint = section.append('p').attr('class', 'shape-hint');
  const counts = section.append('div').attr('class', 'shape-counts');
  const count = (label: string) => {
    const field = counts.append('div').attr('class', 'shape-count');
    field.append('span').attr('class', 'shape-count-label').text(label);
    return field.append('output').attr('aria-label', label).attr('aria-live', 'off');
  };
  const polygonCount = count(t('teach.lineToolReadout.polygonCrossings'));
  const curveCount = count(t('teach.lineToolReadout.curveCrossings'));
  const sentence = section.append('p').attr('class', 'shape-sentence').attr('role', 'status');
  let lastShown: CrossingCounts | null = null;

  return {
    render(state: AppState, frame: FrameResult | null) {
      const { lineTool, line } = state.teach.shape;
      setAttr(toggle.node()!, 'aria-pressed', String(lineTool));
      setText(hint.node()!, lineTool
        ? t('teach.lineToolReadout.dragOnTheEditor')
        : t('teach.lineToolReadout.turnOnTheLine'));
      setAttr(counts.node()!, 'hidden', lineTool && line !== null ? null : '');
      if (!lineTool || line === null) {
        setText(sentence.node()!, '');
        lastShown = null;
        return;
      }
      if (line.from[0] === line.to[0] && line.from[1] === line.to[1]) {
        polygonCount.text('—');
        curveCount.text('—');
        sentence.text(t('teach.lineToolReadout.dragToGiveThe'));
        return;
      }
      if (frame === null || frame.curve.length === 0) {
        polygonCount.text('—');
        curveCount.text('—');
        sentence.text(t('teach.lineToolReadout.thereIsNoCurve'));
        return;
      }
      const polygon = Float64Array.from(state.design.points.flat());
      const next = crossingCounts(polygon, frame.curve, state.design.closed, line);
      const proven = crossingVerdict(frame.info, next).outcome === 'proven';
      const shown = next.curve > next.polygon && proven && lastShown !== null ? lastShown : next;
      lastShown = shown;
      polygonCount.text(String(shown.polygon));
      curveCount.text(String(shown.curve));
      sentence.text(crossingSentence(shown, frame.info));
    },
  };
}
