import { axisBottom, axisLeft, type AxisDomain, type AxisScale } from 'd3-axis';
import type { Selection } from 'd3-selection';
import { createInputsMemo } from '../draw/inputsMemo';
import { PLOT } from './chartFrame';
import { localNumber } from '../format/localNumber';

type Group = Selection<SVGGElement, unknown, null, undefined>;

/** What one chart's axes show: the scales, and the ticks when the default ones will not do. */
export interface AxesSpec<X extends AxisDomain> {
  readonly x: AxisScale<X>;
  readonly y: AxisScale<number>;
  /** The x tick values (default: about 8 of the scale's own). */
  readonly xTicks?: readonly X[];
  readonly xFormat?: (value: X) => string;
  /** About this many y ticks (default 5). */
  readonly yTicks?: number;
}

export interface ChartAxes<X extends AxisDomain> {
  /** Draws both axes; an axis whose scale and ticks are as last drawn is left alone (a redraw rewrites every tick). */
  draw(spec: AxesSpec<X>): void;
}

const number = (value: unknown): string => localNumber(Number(value));

/**
 * The one set of axes every chart uses: x along the plot's bottom, y along its left side, each named by a short label
 * at its end ("x" to the right of the x axis, "φ(x)" above the y axis, left of the title), in viewBox units.
 */
export function createChartAxes<X extends AxisDomain = number>(plot: Group, labels: { readonly x: string; readonly y: string }): ChartAxes<X> {
  const xAxis = plot.append('g').attr('class', 'axis x-axis').attr('transform', `translate(0, ${PLOT.bottom})`);
  const yAxis = plot.append('g').attr('class', 'axis y-axis').attr('transform', `translate(${PLOT.left}, 0)`);
  plot.append('text').attr('class', 'axis-label x-label').attr('x', PLOT.right + 4).attr('y', PLOT.bottom + 4).attr('text-anchor', 'start').text(labels.x);
  // Level with the title line, left of it: above the top tick, clear of the tick labels.
  plot.append('text').attr('class', 'axis-label y-label').attr('x', PLOT.left - 8).attr('y', 20).attr('text-anchor', 'end').text(labels.y);
  const memo = createInputsMemo();
  return {
    draw(spec) {
      const xTicks = spec.xTicks ?? null;
      const yTicks = spec.yTicks ?? 5;
      const key = [...spec.x.domain().map(String), ...spec.x.range(), ...spec.y.domain(), ...spec.y.range(), yTicks, ...(xTicks ?? []).map(String)];
      if (!memo.changed(key)) return;
      const bottom = axisBottom(spec.x).tickSizeOuter(0);
      if (xTicks !== null) bottom.tickValues(xTicks);
      else bottom.ticks(8);
      bottom.tickFormat((value) => (spec.xFormat ? spec.xFormat(value) : number(value)));
      xAxis.call(bottom);
      yAxis.call(axisLeft(spec.y).ticks(yTicks).tickFormat(number));
    },
  };
}
