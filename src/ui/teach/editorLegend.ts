import { select } from 'd3-selection';
import { distinctOverlays, liveOverlay } from '../../state/teach/shownOverlays';
import type { AppState } from '../../state/types';
import type { FrameResult } from '../../worker/protocol';
import { specClass } from '../charts/overlays';
import { setFlag, setText } from '../draw/domWrites';
import { createInputsMemo } from '../draw/inputsMemo';
import { limitKind } from '../format/limitKind';
import { formatMs } from '../../text/number';
import type { View } from '../view';
import { curveShape } from './curveShape';
import { t } from '../../i18n/catalog';

export interface EditorLegendView extends View {
  /** The time the last render of all views took; shown in the speed readout. */
  setDrawMs(ms: number): void;
}

/** One line of the editor's legend: a sample of how it is drawn, and what it is. */
export interface EditorLegendEntry {
  readonly key: string;
  readonly label: string;
  /** The classes of the sample line (editorLegend.css draws them as the editor does). */
  readonly className: string;
}

/** The speed readout: worker compute time, draw time and the number of limit-curve points. */
export function readoutText(frame: FrameResult, drawMs: number | null): string {
  const points = Math.floor(frame.curve.length / 2);
  const draw = drawMs === null ? '—' : formatMs(drawMs);
  return t('legend.readout', { compute: formatMs(frame.computeMs), draw, count: points });
}

/** What the editor draws now, in drawing order: the live curve and polygon, then every overlay, tool and mark. */
export function editorLegendEntries(state: AppState, frame: FrameResult | null): EditorLegendEntry[] {
  const { lessons, shape } = state.teach;
  const kind = frame === null ? 'continuous' : limitKind(frame.info);
  const entries: EditorLegendEntry[] = [];
  const hidden = lessons.iterations.shown && lessons.iterations.hideLimit;
  // A reference series that is the live scheme is the live curve: one line, one entry, named by both.
  const same = liveOverlay(lessons.computed, state.design.scheme);
  if (!hidden) {
    if (kind === 'continuous') entries.push({ key: 'curve', label: same === null ? t('legend.curve') : t('legend.curveSame', { label: same.label }), className: 'sample-curve' });
    else if (kind === 'unknown') entries.push({ key: 'curve', label: t('legend.curveUnknown'), className: 'sample-curve' });
    else if (kind === 'discontinuous') entries.push({ key: 'curve', label: t('legend.curveDiscontinuous'), className: 'sample-curve sample-dots' });
    else entries.push({ key: 'curve', label: t('legend.curveUnbounded'), className: 'sample-curve sample-dots' });
  }
  entries.push({ key: 'polygon', label: t('legend.polygon'), className: 'sample-polygon' });
  if (state.showLevels) entries.push({ key: 'levels', label: t('legend.levels'), className: 'sample-levels' });
  if (lessons.iterations.shown) {
    const { level, alone } = lessons.iterations;
    const label = level === 0 ? t('legend.level0') : alone ? t('legend.level', { level: String(level) }) : t('legend.levelFainter', { level: String(level) });
    entries.push({ key: 'iteration', label, className: 'sample-iteration' });
  }
  for (const series of distinctOverlays(lessons.computed, state.design.scheme)) entries.push({ key: `overlay-${series.label}`, label: series.label, className: specClass(series) });
  if (state.designer.imported !== null) entries.push({ key: 'imported', label: t('curvesIn.legend'), className: 'sample-imported' });
  if (shape.comb) entries.push({ key: 'comb', label: t('legend.comb'), className: 'sample-comb' });
  if (frame !== null && kind === 'continuous' && !hidden && curveShape(state.design.points, frame.curve, state.design.closed).against > 0) {
    entries.push({ key: 'lost', label: t('legend.lost'), className: 'sample-lost' });
  }
  return entries;
}

/**
 * The editor's legend, in a strip under the canvas (never over the curve): one entry for every line the editor
 * draws, and the speed readout when "Show speed" is on.
 */
export function createEditorLegend(container: HTMLElement): EditorLegendView {
  const strip = select(container).append('div').attr('class', 'editor-strip editor-legend');
  const list = strip.append('ul').attr('class', 'editor-legend-list').attr('aria-label', t('legend.name'));
  const readout = strip.append('p').attr('class', 'readout').attr('aria-live', 'off').property('hidden', true);
  const readoutNode = readout.node()!;
  const inputs = createInputsMemo();
  let drawMs: number | null = null;
  let shownFrame: FrameResult | null = null;

  return {
    render(state, frame) {
      shownFrame = state.showReadout ? frame : null;
      setFlag(readoutNode, 'hidden', shownFrame === null);
      setText(readoutNode, shownFrame ? readoutText(shownFrame, drawMs) : '');
      const entries = editorLegendEntries(state, frame);
      if (!inputs.changed([entries.map((e) => `${e.key}|${e.label}|${e.className}`).join('\n')])) return;
      list
        .selectAll<HTMLLIElement, EditorLegendEntry>('li')
        .data(entries, (d) => d.key)
        .join((enter) => {
          const item = enter.append('li');
          item.append('svg').attr('aria-hidden', 'true').attr('viewBox', '0 0 28 10').append('path').attr('d', 'M2,5H26');
          item.append('span');
          return item;
        })
        .attr('data-entry', (d) => d.key)
        .call((item) => item.select('path').attr('class', (d) => `legend-sample ${d.className}`))
        .call((item) => item.select('span').text((d) => d.label))
        .order();
    },
    setDrawMs(ms) {
      drawMs = ms;
      if (shownFrame !== null) setText(readoutNode, readoutText(shownFrame, drawMs));
    },
  };
}
