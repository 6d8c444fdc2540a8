import { distinctOverlays } from '../../state/teach/shownOverlays';
import type { AppState } from '../../state/types';
import { pinTone, type LineStyle, type LineWeight, type OverlaySeries, type OverlaySpec } from '../../state/teach/lessons';
import type { LegendEntry } from './legend';

/** A reference series as the charts draw it: a figure's or sweep's overlay, or a pin. */
export interface ChartOverlay {
  readonly series: OverlaySeries;
  readonly kind: 'overlay' | 'pin';
}

/** The reference series to draw under the live one, as computed for the current polygon: pins first, then the rest. */
export function chartOverlays(state: AppState): ChartOverlay[] {
  // A series that is the live scheme is drawn once, as the live one.
  return distinctOverlays(state.teach.lessons.computed, state.design.scheme).map((series) => ({ series, kind: series.pin === undefined ? 'overlay' : 'pin' }));
}

/** The class list that gives a reference line its muted colour (each pin its own), its dash pattern and its weight. */
export function overlayClass(style: LineStyle, weight: LineWeight, kind: ChartOverlay['kind'], pin?: number): string {
  const tone = kind === 'pin' && pin !== undefined ? ` pin-tone-${pinTone(pin)}` : '';
  return `overlay-line overlay-${kind} line-${style} weight-${weight}${tone}`;
}

/** The classes of a spec's line, pins by their number. */
export function specClass(spec: OverlaySpec): string {
  return overlayClass(spec.style, spec.weight, spec.pin === undefined ? 'overlay' : 'pin', spec.pin);
}

/** The legend of a chart with references: the live series first, then each reference by its own label. */
export function overlayLegend(overlays: readonly ChartOverlay[], liveLabel: string, liveClass = 'legend-live'): LegendEntry[] {
  if (overlays.length === 0) return [];
  return [{ label: liveLabel, className: liveClass }, ...overlays.map((o) => ({ label: o.series.label, className: specClass(o.series) }))];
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
