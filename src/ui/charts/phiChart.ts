import { axisBottom, axisLeft } from 'd3-axis';
import { scaleLinear } from 'd3-scale';
import { line } from 'd3-shape';
import { formatNumber } from '../format/number';
import { schemeParamsText } from '../format/scheme';
import type { View } from '../view';
import { createChartFrame, PLOT } from './chartFrame';
import { chartOverlays, drawLegend, extentOf, overlayClass, type ChartOverlay } from './overlays';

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
  const { params, plot } = createChartFrame(container, 'Refinable function', 'φ');
  const support = plot.append('rect').attr('class', 'phi-support');
  const supportLabel = plot.append('text').attr('class', 'phi-support-label').attr('text-anchor', 'end');
  const xAxis = plot.append('g').attr('class', 'axis x-axis').attr('transform', `translate(0, ${PLOT.bottom})`);
  const yAxis = plot.append('g').attr('class', 'axis y-axis').attr('transform', `translate(${PLOT.left}, 0)`);
  const references = plot.append('g').attr('class', 'phi-overlays');
  const curves = plot.append('g').attr('class', 'phi-curves');
  const legend = plot.append('g').attr('class', 'chart-legend');

  return {
    render(state, frame) {
      params.text(schemeParamsText(state.design.scheme));
      const L = frame?.info.support ?? 0;
      const phi = frame?.phi;
      const ok = frame !== null && phi !== undefined && phi.x.length > 1 && Number.isFinite(L) && L > 0;
      support.attr('hidden', ok ? null : '');
      supportLabel.text(ok ? `support [0, ${formatNumber(L)}]` : 'no φ for this scheme');
      if (!ok) {
        curves.selectAll('path').remove();
        references.selectAll('path').remove();
        drawLegend(legend, [], '');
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
      xAxis.call(
        axisBottom(x)
          .tickValues(integerTicks ? Array.from({ length: L + 1 }, (_, i) => i) : x.ticks(8).filter((t) => t >= 0 && t <= L))
          .tickFormat((v) => formatNumber(Number(v))),
      );
      yAxis.call(axisLeft(y).ticks(5).tickFormat((v) => formatNumber(Number(v))));
      support
        .attr('x', x(0))
        .attr('width', x(L) - x(0))
        .attr('y', PLOT.top)
        .attr('height', PLOT.bottom - PLOT.top);
      supportLabel.attr('x', x(L) - 4).attr('y', PLOT.top + 14);

      const path = line<number>()
        .x((i) => x(phi.x[i] ?? 0))
        .y((i) => y(phi.y[i] ?? 0));
      curves
        .selectAll<SVGPathElement, number[]>('path.phi-line')
        .data([drawnIndices(phi.x.length)], () => 'phi')
        .join('path')
        .attr('class', 'phi-line')
        .attr('d', (indices) => path(indices));
      references
        .selectAll<SVGPathElement, ChartOverlay>('path')
        .data(overlays)
        .join('path')
        .attr('class', (o) => overlayClass(o.series.style, o.series.weight, o.kind))
        .attr('d', (o) => {
          const { x: ox, y: oy } = o.series.phi;
          return line<number>().x((i) => x(ox[i] ?? 0)).y((i) => y(oy[i] ?? 0))(drawnIndices(ox.length));
        });
      drawLegend(legend, overlays, schemeParamsText(state.design.scheme));
    },
  };
}
