import { select, type Selection } from 'd3-selection';
import { uniqueId } from '../dom';

/** The charts draw in fixed viewBox units and scale with their column, so nothing is measured per frame. */
export const CHART_WIDTH = 400;
export const CHART_HEIGHT = 230;
export const MARGIN = { top: 34, right: 14, bottom: 30, left: 44 } as const;

export type Svg = Selection<SVGSVGElement, unknown, null, undefined>;

/**
 * An SVG chart with the accessible name `label`, a title line at the top, and a plot group inside the margins. Its
 * <desc> is the chart's text alternative (its accessible description): each chart writes what it shows there.
 */
export function createChartFrame(container: HTMLElement, label: string, title: string) {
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
  return { svg, params, plot, description };
}

/** The plot's extent in viewBox units. */
export const PLOT = {
  left: MARGIN.left,
  right: CHART_WIDTH - MARGIN.right,
  top: MARGIN.top,
  bottom: CHART_HEIGHT - MARGIN.bottom,
} as const;
