import { limitExists } from '../../core/index';
import { scaleLinear, type LinearScale } from './linearScale';
import { createInputsMemo } from '../draw/inputsMemo';
import { setAttr, setText } from '../draw/domWrites';
import { diffAttr } from '../draw/selectionWrites';
import { drawnUnjoined, limitKind, supportInterval } from '../format/limitKind';
import { schemeParamsText } from '../format/scheme';
import type { View } from '../view';
import { createChartAxes } from './chartAxes';
import { createChartFrame, PLOT } from './chartFrame';
import { drawLegend } from './legend';
import { chartOverlays, extentOf, overlayLegend, specClass, type ChartOverlay } from './overlays';
import { dotsPath } from './samplePath';
import { COLUMNS_PER_UNIT, thinnedLinePath } from './thinnedLine';
import { phiText } from './chartText';
import { t } from '../../i18n/catalog';
import { MAX_PHI_DRAWN } from '../../core/budgets';
import { localNumber } from '../format/localNumber';

const COLUMN = 1 / COLUMNS_PER_UNIT;

/** Which sample indices to draw: all of them, or an even stride that keeps the last one. */
export function drawnIndices(count: number, max = MAX_PHI_DRAWN): number[] {
  if (count <= max) return Array.from({ length: count }, (_, i) => i);
  const stride = Math.ceil((count - 1) / (max - 1));
  const indices: number[] = [];
  for (let i = 0; i < count - 1; i += stride) indices.push(i);
  indices.push(count - 1);
  return indices;
}

/** The x ticks of φ's chart: every integer of the drawn range when there are few, else the scale's own. */
export function phiTicks(left: number, right: number, ticks: (count: number) => number[]): number[] {
  const first = Math.ceil(left);
  const last = Math.floor(right);
  if (last - first <= 12) return Array.from({ length: last - first + 1 }, (_, i) => first + i);
  return ticks(8);
}

/** The φ chart, with a layer above its line for markers and the scales it last drew with (null: no φ drawn). */
export interface PhiChartView extends View {
  readonly markerLayer: SVGGElement;
  scales(): { readonly x: LinearScale; readonly y: LinearScale } | null;
}

/**
 * The refinable function φ (φ(x) = Σ a_k φ(Mx − k)) from the frame's exact samples over muted reference series,
 * the band of its support [first, last] shaded, and the axis spanning every series drawn (Fig. 1's N = 3, 4 run
 * to 4 and 5). A discontinuous φ is drawn as its exact values, unjoined.
 */
export function createPhiChart(container: HTMLElement): PhiChartView {
  const { params, plot, below, setExtraHeight, description } = createChartFrame(container, t('charts.phi.name'), 'φ');
  const support = plot.append('rect').attr('class', 'phi-support');
  const supportLabel = plot.append('text').attr('class', 'phi-support-label').attr('text-anchor', 'start');
  const axes = createChartAxes(plot, { x: 'x', y: 'φ(x)' });
  const references = plot.append('g').attr('class', 'phi-overlays');
  const curves = plot.append('g').attr('class', 'phi-curves');
  const legend = below.append('g').attr('class', 'chart-legend');
  const markerLayer = plot.append('g').attr('class', 'phi-markers').node()!;
  let drawnScales: ReturnType<PhiChartView['scales']> = null;
  const [paramsNode, supportNode, supportLabelNode, descriptionNode] = [params.node()!, support.node()!, supportLabel.node()!, description.node()!];
  // A drag brings a new frame every step with the same φ: nothing here is redrawn then.
  const inputs = createInputsMemo();

  return {
    markerLayer,
    scales: () => drawnScales,
    render(state, frame) {
      const { scheme } = state.design;
      const { computed } = state.teach.lessons;
      if (!inputs.changed([scheme, computed, frame === null, frame?.info], [frame?.phi.x, frame?.phi.y])) return;
      setText(paramsNode, schemeParamsText(scheme));
      const phi = frame?.phi;
      const info = frame?.info;
      const ok = frame !== null && phi !== undefined && info !== undefined && phi.x.length > 1 && phi.x[phi.x.length - 1]! > phi.x[0]!;
      setAttr(supportNode, 'hidden', ok ? null : '');
      if (!ok) {
        setText(supportLabelNode, t('charts.phi.noneShort'));
        setText(descriptionNode, t('charts.phi.none'));
        curves.selectAll('path').remove();
        references.selectAll('path').remove();
        setExtraHeight(drawLegend(legend, []));
        drawnScales = null;
        return;
      }
      const [first, last] = supportInterval(info);
      setText(descriptionNode, phiText(phi.x, phi.y, [first, last]));
      const kind = limitKind(info);
      const range = t('charts.phi.support', { first: localNumber(first), last: localNumber(last) });
      setText(supportLabelNode, kind === 'unbounded' ? t('charts.phi.unbounded', { range }) : kind === 'discontinuous' ? t('charts.phi.discontinuous', { range }) : kind === 'unknown' ? t('charts.phi.unknown', { range }) : range);
      if (!limitExists(info)) {
        setText(supportLabelNode, t('charts.phi.cascadeShort', { level: frame.phiLevel }));
        setText(descriptionNode, t('charts.phi.cascade', { level: frame.phiLevel }));
      }
      const overlays = chartOverlays(state);
      const [low, high] = extentOf([phi.y, ...overlays.map((o) => o.series.phi.y)], 0, 0);
      const [left, right] = extentOf([phi.x, ...overlays.map((o) => o.series.phi.x)], 0, 0);
      // A margin on both sides, so that the support shows as a band where φ lives.
      const pad = Math.max(0.25, (right - left) * 0.06);
      const x = scaleLinear().domain([left - pad, right + pad]).range([PLOT.left, PLOT.right]);
      const y = scaleLinear().domain([low, high === low ? low + 1 : high]).nice().range([PLOT.bottom, PLOT.top]);
      axes.draw({ x, y, xTicks: phiTicks(left, right, (count) => x.ticks(count)) });
      setAttr(supportNode, 'x', String(x(first)));
      setAttr(supportNode, 'width', String(Math.max(0, x(last) - x(first))));
      setAttr(supportNode, 'y', String(PLOT.top));
      setAttr(supportNode, 'height', String(PLOT.bottom - PLOT.top));
      setAttr(supportLabelNode, 'x', String(x(first) + 4));
      setAttr(supportLabelNode, 'y', String(PLOT.top + 14));
      drawnScales = { x, y };

      const unjoined = drawnUnjoined(info);
      curves
        .selectAll<SVGPathElement, null>('path.phi-line')
        .data([null])
        .join('path')
        .attr('class', unjoined ? 'phi-line phi-dots' : 'phi-line')
        .call(diffAttr, 'd', () => (unjoined ? dotsPath(phi.x, phi.y, x, y) : thinnedLinePath(phi, { x, y }, COLUMN)));
      references
        .selectAll<SVGPathElement, ChartOverlay>('path')
        .data(overlays)
        .join('path')
        .call(diffAttr, 'class', (o) => specClass(o.series))
        .call(diffAttr, 'd', (o) => thinnedLinePath(o.series.phi, { x, y }, COLUMN));
      const live = unjoined ? t('charts.phi.liveUnjoined', { params: schemeParamsText(scheme) }) : schemeParamsText(scheme);
      setExtraHeight(drawLegend(legend, overlayLegend(overlays, live, unjoined ? 'legend-live legend-dots' : 'legend-live')));
    },
  };
}
