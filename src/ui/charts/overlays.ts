import type { Selection } from 'd3-selection';
import type { AppState } from '../../state/types';
import type { LineStyle, LineWeight, OverlaySeries } from '../../state/teach/lessons';
import { PLOT } from './chartFrame';

/** A reference series as the charts draw it: a figure's or sweep's overlay, or a pin. */
export interface ChartOverlay {
  readonly series: OverlaySeries;
  readonly kind: 'overlay' | 'pin';
}

type Group = Selection<SVGGElement, unknown, null, undefined>;

/** The reference series to draw under the live one: pins first, then the figure's or sweep's overlays. */
export function chartOverlays(state: AppState): ChartOverlay[] {
  const { pins, computed } = state.teach.lessons;
  return [...pins.map((series) => ({ series, kind: 'pin' as const })), ...computed.map((series) => ({ series, kind: 'overlay' as const }))];
}

/** The class list that gives a reference line its muted colour, its dash pattern and its weight (gallery.css). */
export function overlayClass(style: LineStyle, weight: LineWeight, kind: ChartOverlay['kind']): string {
  return `overlay-line overlay-${kind} line-${style} weight-${weight}`;
}

/** The legend's line length and row height, in viewBox units. */
const SAMPLE = 22;
const ROW = 13;

/**
 * A legend in the plot's top-right corner: one row per reference series, each with a short sample of its line,
 * and a first row for the live series when there are any references.
 */
export function drawLegend(group: Group, overlays: readonly ChartOverlay[], liveLabel: string): void {
  const rows = overlays.length === 0 ? [] : [{ label: liveLabel, className: 'legend-live' }, ...overlays.map((o) => ({
    label: o.kind === 'pin' ? `pinned: ${o.series.label}` : o.series.label,
    className: overlayClass(o.series.style, o.series.weight, o.kind),
  }))];
  const right = PLOT.right - 4;
  group
    .selectAll<SVGGElement, (typeof rows)[number]>('g.legend-row')
    .data(rows)
    .join((enter) => {
      const row = enter.append('g').attr('class', 'legend-row');
      row.append('line').attr('vector-effect', 'non-scaling-stroke');
      row.append('text').attr('text-anchor', 'end').attr('dominant-baseline', 'central');
      return row;
    })
    .attr('transform', (_, i) => `translate(${right}, ${PLOT.top + 6 + i * ROW})`)
    .call((row) => row.select('line').attr('class', (d) => d.className).attr('x1', -SAMPLE).attr('x2', 0).attr('y1', 0).attr('y2', 0))
    .call((row) => row.select('text').attr('class', 'legend-label').attr('x', -SAMPLE - 4).text((d) => d.label));
}

/** The lowest and highest of some arrays and a starting range. */
export function extentOf(arrays: readonly ArrayLike<number>[], low: number, high: number): [number, number] {
  for (const values of arrays) {
    for (let i = 0; i < values.length; i++) {
      const value = values[i]!;
      if (!Number.isFinite(value)) continue;
      if (value < low) low = value;
      if (value > high) high = value;
    }
  }
  return [low, high];
}
