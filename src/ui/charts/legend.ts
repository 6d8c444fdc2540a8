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

/** An entry's label in lines that each fit `room` characters, broken after its commas; one line when it fits. */
export function labelLines(label: string, room: number): string[] {
  if (label.length <= room) return [label];
  const parts = label.split(/(?<=,) /);
  const lines: string[] = [];
  for (const part of parts) {
    const last = lines.length - 1;
    if (last >= 0 && lines[last]!.length + 1 + part.length <= room) lines[last] = `${lines[last]} ${part}`;
    else lines.push(part);
  }
  return lines;
}

/**
 * Where each entry goes: left to right, wrapping to a new row before the chart's right edge, a label too long
 * for a row of its own in lines of its own. `scale` is how much larger than its own size the text is drawn (a
 * narrow column keeps chart text at 12.5 px at least: charts.css).
 */
export function legendLayout(entries: readonly LegendEntry[], width = CHART_WIDTH - MARGIN.left, scale = 1): { x: number; row: number; lines: string[] }[] {
  const char = CHAR * scale;
  const room = Math.max(8, Math.floor((width - SAMPLE - 4) / char));
  let x = 0;
  let row = 0;
  return entries.map((entry) => {
    const lines = labelLines(entry.label, room);
    const size = SAMPLE + 4 + Math.max(...lines.map((line) => line.length)) * char;
    if (x > 0 && (x + size > width || lines.length > 1)) {
      x = 0;
      row++;
    }
    const at = { x, row, lines };
    if (lines.length > 1) {
      row += lines.length - 1;
      x = width;
    } else x += size + GAP;
    return at;
  });
}

/** How much larger than their own size the chart's texts are drawn: 12.5 px at least on screen (charts.css). */
function textScale(group: Group): number {
  const svg = group.node()?.ownerSVGElement;
  const width = svg?.getBoundingClientRect().width ?? 0;
  return width > 0 ? Math.max(1, (12.5 * CHART_WIDTH) / width / 13) : 1;
}

/**
 * Draws the legend in `group` (below the chart's x axis, so never over the data) from `top`; returns the height
 * it takes, 0 for no entries.
 */
export function drawLegend(group: Group, entries: readonly LegendEntry[], top = 6): number {
  const places = legendLayout(entries, CHART_WIDTH - MARGIN.left, entries.length === 0 ? 1 : textScale(group));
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
    .each(function (_, i) {
      const text = this.querySelector('text')!;
      const lines = places[i]!.lines;
      if (text.textContent === lines.join(' ') && text.childElementCount === (lines.length > 1 ? lines.length : 0)) return;
      text.textContent = lines.length === 1 ? lines[0]! : '';
      if (lines.length === 1) return;
      for (const [k, line] of lines.entries()) {
        const span = text.ownerDocument.createElementNS('http://www.w3.org/2000/svg', 'tspan');
        span.setAttribute('x', String(SAMPLE + 4));
        span.setAttribute('dy', k === 0 ? '0' : String(ROW));
        span.textContent = line;
        text.append(span);
      }
    });
  const last = places[places.length - 1];
  const rows = last === undefined ? 0 : last.row + last.lines.length;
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
