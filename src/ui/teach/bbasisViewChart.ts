import { axisBottom, axisLeft } from 'd3-axis';
import { scaleLinear } from 'd3-scale';
import { line } from 'd3-shape';
import type { BBasisOutput } from '../../worker/jobs/bbasis';
import { createChartFrame, PLOT } from '../charts/chartFrame';
import { drawnIndices } from '../charts/phiChart';
import { formatNumber } from '../format/number';

export interface BBasisChart {
  draw(output: BBasisOutput, title: string): void;
  clear(message: string): void;
}

/** The chart "B-basis": the shifted φ(x − i) dashed and the blending B-basis b_i solid on [α, β], as in the GPP figures. */
export function createBBasisChart(container: HTMLElement): BBasisChart {
  const { params, plot } = createChartFrame(container, 'B-basis', 'B-basis');
  const xAxis = plot.append('g').attr('class', 'axis x-axis').attr('transform', `translate(0, ${PLOT.bottom})`);
  const yAxis = plot.append('g').attr('class', 'axis y-axis').attr('transform', `translate(${PLOT.left}, 0)`);
  const shifted = plot.append('g').attr('class', 'bb-shifted-group');
  const basis = plot.append('g').attr('class', 'bb-basis-group');
  const note = plot.append('text').attr('class', 'sf-note').attr('x', (PLOT.left + PLOT.right) / 2).attr('y', (PLOT.top + PLOT.bottom) / 2).attr('text-anchor', 'middle');

  return {
    draw(output, title) {
      note.text('');
      params.text(title);
      const { x: grid } = output;
      const x = scaleLinear().domain([grid[0]!, grid[grid.length - 1]!]).range([PLOT.left, PLOT.right]);
      const y = scaleLinear().domain([0, 1]).range([PLOT.bottom, PLOT.top]);
      const wholeTicks = grid[grid.length - 1]! - grid[0]! <= 16;
      xAxis.call(axisBottom(x).ticks(wholeTicks ? grid[grid.length - 1]! - grid[0]! : 8).tickFormat((v) => formatNumber(Number(v))));
      yAxis.call(axisLeft(y).ticks(4).tickFormat((v) => formatNumber(Number(v))));
      const indices = drawnIndices(grid.length);
      const path = (values: Float64Array) => line<number>().x((i) => x(grid[i]!)).y((i) => y(values[i]!))(indices);
      shifted.selectAll<SVGPathElement, Float64Array>('path').data(output.shifted).join('path').attr('class', 'bb-shifted').attr('d', path);
      basis
        .selectAll<SVGPathElement, Float64Array>('path')
        .data(output.basis)
        .join('path')
        .attr('class', (_, i) => `bb-basis bb-tone-${i % 4}`)
        .attr('d', path);
    },
    clear(message) {
      params.text('');
      shifted.selectAll('path').remove();
      basis.selectAll('path').remove();
      note.text(message);
    },
  };
}
