import { axisBottom, axisLeft } from 'd3-axis';
import { scaleLinear } from 'd3-scale';
import { line } from 'd3-shape';
import type { LineStyle } from '../../state/teach/lessons';
import type { OperatorOutput } from '../../worker/jobs/operator';
import { createChartFrame, PLOT } from '../charts/chartFrame';
import { drawnIndices } from '../charts/phiChart';
import { valueScale } from '../charts/valueScale';
import { formatNumber } from '../format/number';

const SUPERSCRIPTS = '⁰¹²³⁴⁵⁶⁷⁸⁹';
const superscript = (n: number): string => String(n).replace('-', '⁻').replace(/\d/g, (d) => SUPERSCRIPTS[Number(d)]!);

/** What the chart draws: f thin, the samples of the first scheme as circles, each S f in its line style. */
export interface FunctionModeChart {
  /** Draws S f; returns why it cannot be drawn (values out of reach), or null. */
  draw(output: OperatorOutput, styles: readonly LineStyle[], labels: readonly string[]): string | null;
  clear(message: string): void;
}

/** The chart "Operator S f": (S f)(x) = Σ f(ξ_k) φ(x − k) over [a, b] with f and the points (ξ_k, f(ξ_k)). */
export function createFunctionModeChart(container: HTMLElement): FunctionModeChart {
  const { svg, params, plot } = createChartFrame(container, 'Operator S f', 'S f');
  svg.classed('sf-chart', true);
  const xAxis = plot.append('g').attr('class', 'axis x-axis').attr('transform', `translate(0, ${PLOT.bottom})`);
  const yAxis = plot.append('g').attr('class', 'axis y-axis').attr('transform', `translate(${PLOT.left}, 0)`);
  const fLine = plot.append('path').attr('class', 'sf-f');
  const operators = plot.append('g').attr('class', 'sf-operators');
  const samples = plot.append('g').attr('class', 'sf-samples');
  const unit = plot.append('text').attr('class', 'sf-unit').attr('x', PLOT.left + 4).attr('y', PLOT.top + 10);
  const note = plot.append('text').attr('class', 'sf-note').attr('x', (PLOT.left + PLOT.right) / 2).attr('y', (PLOT.top + PLOT.bottom) / 2).attr('text-anchor', 'middle');

  function clear(message: string): void {
    fLine.attr('d', null);
    operators.selectAll('path').remove();
    samples.selectAll('circle').remove();
    params.text('');
    unit.text('');
    note.text(message);
  }

  return {
    draw(output, styles, labels) {
      note.text('');
      const { f, curves } = output;
      const a = f.x[0] ?? 0;
      const b = f.x[f.x.length - 1] ?? 1;
      const range = curves.length > 0 ? valueScale(curves.flatMap((curve) => [curve.values.y, curve.samples.y])) : valueScale([f.y]);
      if (!range.ok) {
        clear(`S f cannot be drawn: ${range.reason}`);
        return range.reason;
      }
      const { low, high, exponent } = range;
      const pad = (high - low) * 0.08 || Math.abs(high) * 0.08 || 1;
      const x = scaleLinear().domain([a, b]).range([PLOT.left, PLOT.right]);
      const scaled = scaleLinear().domain([low - pad, high + pad]).nice().range([PLOT.bottom, PLOT.top]);
      // The axis is in units of 10^exponent; y takes values as they are.
      const y = (v: number): number => scaled(range.scale(v));
      xAxis.call(axisBottom(x).ticks(8).tickFormat((v) => formatNumber(Number(v))));
      yAxis.call(axisLeft(scaled).ticks(5).tickFormat((v) => formatNumber(Number(v))));
      params.text(labels.join(' · '));
      unit.text(exponent === 0 ? '' : `× 10${superscript(exponent)}`);

      // f may be unbounded on [a, b] (1/x): clip it to the plot rather than let it squash S f.
      const [y0, y1] = scaled.domain() as [number, number];
      const inside = (v: number) => Number.isFinite(v) && v >= y0 - (y1 - y0) && v <= y1 + (y1 - y0);
      const fPath = line<number>()
        .defined((i) => inside(range.scale(f.y[i]!)))
        .x((i) => x(f.x[i]!))
        .y((i) => scaled(Math.min(y1, Math.max(y0, range.scale(f.y[i]!)))));
      fLine.attr('d', fPath(drawnIndices(f.x.length)));

      operators
        .selectAll<SVGPathElement, number>('path')
        .data(curves.map((_, k) => k))
        .join('path')
        .attr('class', (k) => `sf-operator line-${styles[k] ?? 'solid'}`)
        .attr('data-scheme', (k) => labels[k] ?? '')
        .attr('d', (k) => {
          const { x: vx, y: vy } = curves[k]!.values;
          return line<number>().defined((i) => Number.isFinite(vy[i]!)).x((i) => x(vx[i]!)).y((i) => y(vy[i]!))(drawnIndices(vx.length));
        });

      const first = curves[0]?.samples;
      const points = first ? Array.from(first.x, (xi, i) => [xi, first.y[i]!] as const).filter(([, v]) => Number.isFinite(v)) : [];
      samples
        .selectAll<SVGCircleElement, readonly [number, number]>('circle')
        .data(points)
        .join('circle')
        .attr('class', 'sf-sample')
        .attr('r', 3.5)
        .attr('cx', ([xi]) => x(xi))
        .attr('cy', ([, v]) => y(v));
      return null;
    },
    clear,
  };
}
