import { limitExists } from '../../core/index';
import { axisBottom, axisLeft } from 'd3-axis';
import { scaleLinear } from 'd3-scale';
import { createInputsMemo } from '../draw/inputsMemo';
import { setAttr, setText } from '../draw/domWrites';
import { diffAttr } from '../draw/selectionWrites';
import { formatNumber } from '../format/number';
import { schemeParamsText } from '../format/scheme';
import type { View } from '../view';
import { createChartFrame, PLOT } from './chartFrame';
import { chartOverlays, drawLegend, extentOf, overlayClass, type ChartOverlay } from './overlays';
import { COLUMNS_PER_UNIT, thinnedLinePath } from './thinnedLine';
import { phiText } from './chartText';

const COLUMN = 1 / COLUMNS_PER_UNIT;

/** More samples than this are thinned for drawing: a 400-unit-wide chart cannot show them. */
const MAX_DRAWN = 1600;

/** Which sample indices to draw: all of them, or an even stride that keeps the last one. */
export function drawnIndices(count: number, max = MAX_DRAWN): number[] {
  if (count <= max) return Array.from({ length: count }, (_, i) => i);
  const stride = Math.ceil((count - 1) / (max - 1));
  const indices: number[] = [];
  for (let i = 0; i < count - 1; i += stride) indices.push(i);
  indices.push(count - 1);
  return indices;
}

/** The refinable function φ (φ(x) = Σ a_k φ(Mx − k)) from the frame's exact samples, on its support [0, L], over muted reference series. */
export function createPhiChart(container: HTMLElement): View {
  const { params, plot, description } = createChartFrame(container, 'Refinable function', 'φ');
  const support = plot.append('rect').attr('class', 'phi-support');
  const supportLabel = plot.append('text').attr('class', 'phi-support-label').attr('text-anchor', 'start');
  const xAxis = plot.append('g').attr('class', 'axis x-axis').attr('transform', `translate(0, ${PLOT.bottom})`);
  const yAxis = plot.append('g').attr('class', 'axis y-axis').attr('transform', `translate(${PLOT.left}, 0)`);
  const references = plot.append('g').attr('class', 'phi-overlays');
  const curves = plot.append('g').attr('class', 'phi-curves');
  const legend = plot.append('g').attr('class', 'chart-legend');
  const [paramsNode, supportNode, supportLabelNode, descriptionNode] = [params.node()!, support.node()!, supportLabel.node()!, description.node()!];
  // A drag brings a new frame every step with the same φ: nothing here is redrawn then.
  const inputs = createInputsMemo();
  const axes = createInputsMemo();

  return {
    render(state, frame) {
      const { scheme } = state.design;
      const { pins, computed } = state.teach.lessons;
      if (!inputs.changed([scheme, pins, computed, frame === null, frame?.info.supportLength], [frame?.phi.x, frame?.phi.y])) return;
      setText(paramsNode, schemeParamsText(scheme));
      const L = frame?.info.supportLength ?? 0;
      const [s0, s1] = frame?.info.support ?? [0, 0];
      const phi = frame?.phi;
      const ok = frame !== null && phi !== undefined && phi.x.length > 1 && Number.isFinite(L) && L > 0;
      setAttr(supportNode, 'hidden', ok ? null : '');
      const limit = ok && limitExists(frame.info);
      setText(supportLabelNode, !ok ? 'no φ for this scheme' : limit ? `support [${formatNumber(s0)}, ${formatNumber(s1)}]` : `no φ: cascade, level ${frame.phiLevel}`);
      setText(
        descriptionNode,
        !ok ? 'No φ is drawn for this scheme.' : limit ? phiText(phi.x, phi.y, [s0, s1]) : `No φ: this mask's cascade does not converge; its level ${frame.phiLevel} is drawn.`,
      );
      if (!ok) {
        curves.selectAll('path').remove();
        references.selectAll('path').remove();
        drawLegend(legend, [], '');
        axes.reset();
        return;
      }
      const overlays = chartOverlays(state);
      const [low, high] = extentOf([phi.y, ...overlays.map((o) => o.series.phi.y)], 0, 0);
      const [, right] = extentOf(overlays.map((o) => o.series.phi.x), 0, L);
      // A margin on both sides, so that the support [0, L] shows as a band where φ lives.
      const pad = Math.max(0.25, right * 0.06);
      const x = scaleLinear().domain([-pad, right + pad]).range([PLOT.left, PLOT.right]);
      const y = scaleLinear().domain([low, high === low ? low + 1 : high]).nice().range([PLOT.bottom, PLOT.top]);

      const integerTicks = L <= 12 && Number.isInteger(L);
      const xTicks = integerTicks ? Array.from({ length: L + 1 }, (_, i) => i) : x.ticks(8).filter((t) => t >= 0 && t <= L);
      // Redrawing an axis rewrites every tick; the domains only change with the support or φ's range.
      if (axes.changed([...x.domain(), ...y.domain(), ...xTicks, s0, s1])) {
        xAxis.call(axisBottom(x).tickValues(xTicks).tickFormat((v) => formatNumber(Number(v))));
        yAxis.call(axisLeft(y).ticks(5).tickFormat((v) => formatNumber(Number(v))));
        setAttr(supportNode, 'x', String(x(s0)));
        setAttr(supportNode, 'width', String(x(s1) - x(s0)));
        setAttr(supportNode, 'y', String(PLOT.top));
        setAttr(supportNode, 'height', String(PLOT.bottom - PLOT.top));
        // Top left, where φ is near zero: the legend of reference series takes the top right.
        setAttr(supportLabelNode, 'x', String(x(0) + 4));
        setAttr(supportLabelNode, 'y', String(PLOT.top + 14));
      }

      curves
        .selectAll<SVGPathElement, null>('path.phi-line')
        .data([null])
        .join('path')
        .attr('class', 'phi-line')
        .call(diffAttr, 'd', () => thinnedLinePath(phi.x, phi.y, x, y, COLUMN));
      references
        .selectAll<SVGPathElement, ChartOverlay>('path')
        .data(overlays)
        .join('path')
        .call(diffAttr, 'class', (o) => overlayClass(o.series.style, o.series.weight, o.kind))
        .call(diffAttr, 'd', (o) => thinnedLinePath(o.series.phi.x, o.series.phi.y, x, y, COLUMN));
      drawLegend(legend, overlays, schemeParamsText(scheme));
    },
  };
}
