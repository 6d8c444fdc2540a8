import { scaleLinear } from 'd3-scale';
import { line } from 'd3-shape';
import type { LineStyle } from '../../state/teach/lessons';
import type { OperatorOutput } from '../../worker/jobs/operator';
import { createChartAxes } from '../charts/chartAxes';
import { createChartFrame, PLOT } from '../charts/chartFrame';
import { drawLegend, type LegendEntry } from '../charts/legend';
import { drawnIndices } from '../charts/phiChart';
import { valueScale } from '../charts/valueScale';
import { t } from '../../i18n/catalog';

const SUPERSCRIPTS = '⁰¹²³⁴⁵⁶⁷⁸⁹';
const superscript = (n: number): string => String(n).replace('-', '⁻').replace(/\d/g, (d) => SUPERSCRIPTS[Number(d)]!);

/** What the chart draws: f thin, each scheme's samples with its own marker, each S f in its line style. */
export interface FunctionModeChart {
  /** Draws S f; returns why it cannot be drawn (values out of reach), or null. */
  draw(output: OperatorOutput, styles: readonly LineStyle[], labels: readonly string[]): string | null;
  clear(message: string): void;
}

/** The papers draw the samples as circles; each scheme's are filled its own way (Fig. 1 shows N = 2, 3, 4): open, ink, grey. */
const TONES = 3;
/** The strip under the data where lost shape is marked, one row per scheme. */
const STRIP = 5;

interface SamplePoint {
  readonly scheme: number;
  readonly x: number;
  readonly y: number;
}

/**
 * The chart "Operator S f": (S f)(x) = Σ f(ξ_k) φ(x − k) over [a, b] with f and the points (ξ_k, f(ξ_k)) of every
 * scheme drawn (their nodes ξ_k = k + L/2 differ with L), and a red band under the data wherever S f turns against
 * its samples ("lost here").
 */
export function createFunctionModeChart(container: HTMLElement): FunctionModeChart {
  const { svg, params, plot, below, setExtraHeight } = createChartFrame(container, t('teach.functionModeChart.operatorSF'), 'S f');
  svg.classed('sf-chart', true);
  const axes = createChartAxes(plot, { x: 'x', y: 'S f' });
  const bands = plot.append('g').attr('class', 'sf-lost');
  const fLine = plot.append('path').attr('class', 'sf-f');
  const operators = plot.append('g').attr('class', 'sf-operators');
  const samples = plot.append('g').attr('class', 'sf-samples');
  const legend = below.append('g').attr('class', 'chart-legend');
  const unit = plot.append('text').attr('class', 'sf-unit').attr('x', PLOT.left + 4).attr('y', PLOT.top + 10);
  const note = plot.append('text').attr('class', 'sf-note').attr('x', (PLOT.left + PLOT.right) / 2).attr('y', (PLOT.top + PLOT.bottom) / 2).attr('text-anchor', 'middle');

  function clear(message: string): void {
    fLine.attr('d', null);
    operators.selectAll('path').remove();
    samples.selectAll('circle').remove();
    bands.selectAll('rect').remove();
    setExtraHeight(drawLegend(legend, []));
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
        clear(t('teach.sf.cannot', { reason: range.reason }));
        return range.reason;
      }
      const { low, high, exponent } = range;
      const pad = (high - low) * 0.08 || Math.abs(high) * 0.08 || 1;
      const x = scaleLinear().domain([a, b]).range([PLOT.left, PLOT.right]);
      const scaled = scaleLinear().domain([low - pad, high + pad]).nice().range([PLOT.bottom - STRIP * curves.length, PLOT.top]);
      // The axis is in units of 10^exponent; y takes values as they are.
      const y = (v: number): number => scaled(range.scale(v));
      axes.draw({ x, y: scaled });
      unit.text(exponent === 0 ? '' : `× 10${superscript(exponent)}`);
      params.text(labels.length === 1 ? (labels[0] ?? '') : `${labels.length} schemes`);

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

      const points: SamplePoint[] = curves.flatMap((curve, scheme) =>
        Array.from(curve.samples.x, (xi, i) => ({ scheme, x: xi, y: curve.samples.y[i]! })).filter((p) => Number.isFinite(p.y)),
      );
      // Later schemes' circles smaller, so that coinciding samples (N = 2 and 4 share the half-integers) both show.
      samples
        .selectAll<SVGCircleElement, SamplePoint>('circle')
        .data(points)
        .join('circle')
        .attr('class', (p) => `sf-sample sf-sample-${p.scheme % TONES}`)
        .attr('data-scheme', (p) => labels[p.scheme] ?? '')
        .attr('r', (p) => 4 - 0.8 * (p.scheme % TONES))
        .attr('cx', (p) => x(p.x))
        .attr('cy', (p) => y(p.y));

      const lost = curves.flatMap((curve, scheme) => {
        const intervals = [...curve.shape.monotone.lost, ...curve.shape.convex.lost];
        return intervals.map(([from, to]) => ({ scheme, from, to }));
      });
      bands
        .selectAll<SVGRectElement, (typeof lost)[number]>('rect')
        .data(lost)
        .join('rect')
        .attr('class', 'lost-band')
        .attr('data-scheme', (d) => labels[d.scheme] ?? '')
        .attr('x', (d) => x(d.from) - 1.5)
        .attr('width', (d) => Math.max(3, x(d.to) - x(d.from) + 3))
        .attr('y', (d) => PLOT.bottom - STRIP * (curves.length - d.scheme))
        .attr('height', STRIP - 1);

      const entries: LegendEntry[] = [
        { label: 'f', className: 'sf-f' },
        ...curves.map((_, k) => ({ label: t('teach.sf.samples', { label: labels[k] ?? '' }), className: `sf-operator line-${styles[k] ?? 'solid'}`, marker: 'circle' as const, markerClass: `sf-sample sf-sample-${k % TONES}` })),
      ];
      if (lost.length > 0) entries.push({ label: t('teach.functionModeChart.shapeLostHere'), className: 'lost-tick' });
      setExtraHeight(drawLegend(legend, entries));
      return null;
    },
    clear,
  };
}
