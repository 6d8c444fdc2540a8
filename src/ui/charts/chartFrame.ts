import { select, type Selection } from 'd3-selection';
import { uniqueId } from '../dom';

/** The charts draw in fixed viewBox units and scale with their column, so nothing is measured per frame. */
export const CHART_WIDTH = 400;
export const CHART_HEIGHT = 230;
export const MARGIN = { top: 34, right: 14, bottom: 30, left: 44 } as const;

export type Svg = Selection<SVGSVGElement, unknown, null, undefined>;
export type Group = Selection<SVGGElement, unknown, null, undefined>;

export interface ChartFrame {
  readonly svg: Svg;
  readonly params: Selection<SVGTSpanElement, unknown, null, undefined>;
  readonly plot: Group;
  /** The chart's text alternative (its accessible description): each chart writes what it shows there. */
  readonly description: Selection<SVGDescElement, unknown, null, undefined>;
  /** Below the x axis, outside the data: the legend's rows. */
  readonly below: Group;
  /** Makes room for `extra` viewBox units under the x axis (the legend), so that nothing is drawn over the data. */
  setExtraHeight(extra: number): void;
}

/**
 * An SVG chart with the accessible name `label`, a title line at the top, a plot group inside the margins and a
 * group under the x axis for the legend. Its <desc> is the chart's text alternative.
 */
export function createChartFrame(container: HTMLElement, label: string, title: string): ChartFrame {
  const descriptionId = uniqueId('chart-description');
  const svg: Svg = select(container)
    .append('svg')
    .attr('role', 'img')
    .attr('aria-label', label)
    .attr('aria-describedby', descriptionId)
    .attr('viewBox', `0 0 ${CHART_WIDTH} ${CHART_HEIGHT}`)
    .attr('preserveAspectRatio', 'xMidYMid meet');
  const description = svg.append('desc').attr('id', descriptionId);
  const heading = svg.append('text').attr('class', 'chart-title').attr('x', MARGIN.left).attr('y', 20);
  heading.append('tspan').attr('class', 'chart-name').text(title);
  const params = heading.append('tspan').attr('class', 'chart-params').attr('dx', 10);
  const plot = svg.append('g').attr('class', 'plot');
  const below = svg.append('g').attr('class', 'chart-below').attr('transform', `translate(0, ${CHART_HEIGHT})`);
  let height = CHART_HEIGHT;
  return {
    svg,
    params,
    plot,
    description,
    below,
    setExtraHeight(extra) {
      const next = CHART_HEIGHT + Math.max(0, Math.ceil(extra));
      if (next === height) return;
      height = next;
      svg.attr('viewBox', `0 0 ${CHART_WIDTH} ${height}`);
    },
  };
}

/** The plot's extent in viewBox units. */
export const PLOT = {
  left: MARGIN.left,
  right: CHART_WIDTH - MARGIN.right,
  top: MARGIN.top,
  bottom: CHART_HEIGHT - MARGIN.bottom,
} as const;
