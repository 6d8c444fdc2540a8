import { scaleLinear } from 'd3-scale';
import { select } from 'd3-selection';
import { line } from 'd3-shape';
import { createChartAxes } from '../charts/chartAxes';
import { createChartFrame, PLOT } from '../charts/chartFrame';
import { drawnIndices } from '../charts/phiChart';
import { diffAttr } from '../draw/selectionWrites';
import { t } from '../../i18n/catalog';
import { localNumber } from '../format/localNumber';

/** The κ axis shows up to this many times the typical |κ|; a spike runs off the top or bottom. */
const SPIKE = 3;

/** The plot's κ range: all of κ, unless spikes would flatten the rest; always including 0. */
export function curvatureRange(kappa: Float64Array): [number, number] {
  const finite = Array.from(kappa).filter(Number.isFinite);
  if (finite.length === 0) return [-1, 1];
  const sorted = finite.map(Math.abs).sort((a, b) => a - b);
  const cap = SPIKE * Math.max(sorted[Math.floor(0.9 * (sorted.length - 1))]!, 1e-300);
  const low = Math.max(-cap, finite.reduce((m, k) => Math.min(m, k), 0));
  const high = Math.min(cap, finite.reduce((m, k) => Math.max(m, k), 0));
  return low === high ? [low - 1, high + 1] : [low, high];
}

/** A small chart of the curvature κ(t) against the curve parameter t (spacing 1/M^level). */
export function createCurvaturePlot(container: HTMLElement) {
  const holder = select(container).append('div').attr('class', 'chart shape-kappa-chart');
  const { params, plot } = createChartFrame(holder.node()!, t('teach.combPlot.curvaturePlot'), 'κ(t)');
  const zero = plot.append('line').attr('class', 'kappa-zero');
  const axes = createChartAxes(plot, { x: 't', y: 'κ' });
  const curve = plot.append('path').attr('class', 'kappa-line');

  return {
    /** Plots κ_i at t_i = i·spacing, or hides the chart when `kappa` is null. */
    render(kappa: Float64Array | null, spacing: number): void {
      holder.call(diffAttr, 'hidden', () => (kappa === null ? '' : null));
      if (kappa === null) return;
      const [low, high] = curvatureRange(kappa);
      const x = scaleLinear().domain([0, Math.max(spacing, (kappa.length - 1) * spacing)]).range([PLOT.left, PLOT.right]);
      const y = scaleLinear().domain([low, high]).nice().range([PLOT.bottom, PLOT.top]);
      const [bottom, top] = y.domain() as [number, number];
      params.text(t('readout.comb.samples', { count: kappa.length, spacing: localNumber(spacing) }));
      axes.draw({ x, y });
      zero.attr('x1', PLOT.left).attr('x2', PLOT.right).attr('y1', y(0)).attr('y2', y(0));
      const path = line<number>()
        .defined((i) => Number.isFinite(kappa[i]!))
        .x((i) => x(i * spacing))
        .y((i) => y(Math.min(top, Math.max(bottom, kappa[i]!))));
      curve.attr('d', path(drawnIndices(kappa.length)));
    },
  };
}
