import type { Group } from './chartFrame';
import { CHART_WIDTH, MARGIN } from './chartFrame';

/** One legend entry: a short sample of the series' line (with its marker, if it has one) and its name. */
export interface LegendEntry {
  readonly label: string;
  /** The classes of the sample line, the same as the series' own. */
  readonly className: string;
  readonly marker?: 'circle' | 'square' | 'diamond';
  /** The marker's classes, when it is filled like the series' own markers. */
  readonly markerClass?: string;
}

/** The sample's length, the row height and the text's size, in viewBox units; the width per character is an estimate. */
const SAMPLE = 22;
const ROW = 17;
const CHAR = 7;
const GAP = 14;

/** Where each entry goes: left to right, wrapping to a new row before the chart's right edge. */
export function legendLayout(entries: readonly LegendEntry[], width = CHART_WIDTH - MARGIN.left): { x: number; row: number }[] {
  let x = 0;
  let row = 0;
  return entries.map((entry) => {
    const size = SAMPLE + 4 + entry.label.length * CHAR;
    if (x > 0 && x + size > width) {
      x = 0;
      row++;
    }
    const at = { x, row };
    x += size + GAP;
    return at;
  });
}

/**
 * Draws the legend in `group` (below the chart's x axis, so never over the data) from `top`; returns the height
 * it takes, 0 for no entries.
 */
export function drawLegend(group: Group, entries: readonly LegendEntry[], top = 6): number {
  const places = legendLayout(entries);
  group
    .selectAll<SVGGElement, LegendEntry>('g.legend-row')
    .data(entries)
    .join((enter) => {
      const row = enter.append('g').attr('class', 'legend-row');
      row.append('line').attr('x1', 0).attr('x2', SAMPLE).attr('y1', 0).attr('y2', 0);
      row.append('path').attr('class', 'legend-marker');
      row.append('text').attr('class', 'legend-label').attr('x', SAMPLE + 4).attr('dominant-baseline', 'central');
      return row;
    })
    .attr('transform', (_, i) => `translate(${MARGIN.left + places[i]!.x}, ${top + ROW / 2 + places[i]!.row * ROW})`)
    .call((row) => row.select('line').attr('class', (d) => d.className))
    .call((row) => row.select('path').attr('class', (d) => d.markerClass ?? 'legend-marker').attr('d', (d) => markerPath(d.marker, SAMPLE / 2, 0, 3)))
    .call((row) => row.select('text').text((d) => d.label));
  const rows = places.length === 0 ? 0 : places[places.length - 1]!.row + 1;
  return rows === 0 ? 0 : top + rows * ROW + 4;
}

/** A marker's path at (x, y) with radius r: the three shapes that tell sample series apart (Fig. 1). */
export function markerPath(marker: LegendEntry['marker'], x: number, y: number, r: number): string {
  switch (marker) {
    case 'circle':
      return `M${x - r},${y}a${r},${r} 0 1,0 ${2 * r},0a${r},${r} 0 1,0 ${-2 * r},0Z`;
    case 'square':
      return `M${x - r},${y - r}h${2 * r}v${2 * r}h${-2 * r}Z`;
    case 'diamond':
      return `M${x},${y - r * 1.3}l${r * 1.3},${r * 1.3}l${-r * 1.3},${r * 1.3}l${-r * 1.3},${-r * 1.3}Z`;
    default:
      return '';
  }
}
