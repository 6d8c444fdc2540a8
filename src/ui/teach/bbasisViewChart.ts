import { scaleLinear } from 'd3-scale';
import { line } from 'd3-shape';
import type { BBasisOutput } from '../../worker/jobs/bbasis';
import { createChartAxes } from '../charts/chartAxes';
import { createChartFrame, PLOT } from '../charts/chartFrame';
import { drawLegend } from '../charts/legend';
import { drawnIndices } from '../charts/phiChart';
import { subscript } from '../../text/number';
import { t } from '../../i18n/catalog';

export interface BBasisChart {
  draw(output: BBasisOutput, title: string): void;
  clear(message: string): void;
}

/** Distinct colours for the basis functions; with more functions the colours repeat, ten apart, and the labels tell them apart. */
export const BASIS_TONES = 10;

/** Where a function's label goes: above its highest sample, so each b_i is named beside its own peak. */
export function peakOf(values: Float64Array): number {
  let best = 0;
  for (let i = 1; i < values.length; i++) if (values[i]! > values[best]!) best = i;
  return best;
}

/**
 * The chart "B-basis": the shifted φ(x − i) dashed and grey, and the blending B-basis b_i solid on [α, β], each in
 * its own colour and labelled b_i at its peak, as in the GPP figures; the legend says which is which.
 */
export function createBBasisChart(container: HTMLElement): BBasisChart {
  const { params, plot, below, setExtraHeight } = createChartFrame(container, t('teach.bbasis.name'), t('teach.bbasis.name'));
  const axes = createChartAxes(plot, { x: 'x', y: 'bᵢ(x)' });
  const shifted = plot.append('g').attr('class', 'bb-shifted-group');
  const basis = plot.append('g').attr('class', 'bb-basis-group');
  const labels = plot.append('g').attr('class', 'bb-labels');
  const legend = below.append('g').attr('class', 'chart-legend');
  const note = plot.append('text').attr('class', 'sf-note').attr('x', (PLOT.left + PLOT.right) / 2).attr('y', (PLOT.top + PLOT.bottom) / 2).attr('text-anchor', 'middle');

  return {
    draw(output, title) {
      note.text('');
      params.text(title);
      const { x: grid } = output;
      const a = grid[0]!;
      const b = grid[grid.length - 1]!;
      const x = scaleLinear().domain([a, b]).range([PLOT.left, PLOT.right]);
      const y = scaleLinear().domain([0, 1]).range([PLOT.bottom, PLOT.top]);
      const whole = b - a <= 16;
      axes.draw({ x, y, yTicks: 4, ...(whole ? { xTicks: Array.from({ length: b - a + 1 }, (_, i) => a + i) } : {}) });
      const indices = drawnIndices(grid.length);
      const path = (values: Float64Array) => line<number>().x((i) => x(grid[i]!)).y((i) => y(values[i]!))(indices);
      shifted.selectAll<SVGPathElement, Float64Array>('path').data(output.shifted).join('path').attr('class', 'bb-shifted').attr('d', path);
      basis
        .selectAll<SVGPathElement, Float64Array>('path')
        .data(output.basis)
        .join('path')
        .attr('class', (_, i) => `bb-basis series-tone-${i % BASIS_TONES}`)
        .attr('data-index', (_, i) => i)
        .attr('d', path);
      labels
        .selectAll<SVGTextElement, Float64Array>('text')
        .data(output.basis)
        .join('text')
        .attr('class', (_, i) => `series-label series-tone-${i % BASIS_TONES}`)
        .attr('text-anchor', (values) => (peakOf(values) === 0 ? 'start' : peakOf(values) === values.length - 1 ? 'end' : 'middle'))
        .attr('x', (values) => x(grid[peakOf(values)]!) + (peakOf(values) === 0 ? 3 : peakOf(values) === values.length - 1 ? -3 : 0))
        .attr('y', (values) => Math.max(PLOT.top + 10, y(values[peakOf(values)]!) - 5))
        .text((_, i) => `b${subscript(i)}`);
      setExtraHeight(
        drawLegend(legend, [
          { label: t('teach.bbasis.legendBasis', { last: subscript(output.n - 1) }), className: 'bb-basis series-tone-0' },
          { label: t('teach.bbasis.legendShifted'), className: 'bb-shifted' },
        ]),
      );
    },
    clear(message) {
      params.text('');
      shifted.selectAll('path').remove();
      basis.selectAll('path').remove();
      labels.selectAll('text').remove();
      setExtraHeight(drawLegend(legend, []));
      note.text(message);
    },
  };
}
