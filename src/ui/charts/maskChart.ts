import { scaleBand } from './bandScale';
import { scaleLinear } from './linearScale';
import { select, type Selection } from 'd3-selection';
import { coefficientLabel, coefficientTitle } from '../format/coefficient';
import { subscript } from '../../text/number';
import type { Dispatch, View } from '../view';
import { createBarDrag } from './maskBarDrag';
import { createChartAxes } from './chartAxes';
import { createChartFrame, PLOT } from './chartFrame';
import { drawLegend } from './legend';
import { chartOverlays, extentOf, overlayLegend, specClass, type ChartOverlay } from './overlays';
import { schemeParamsText } from '../format/scheme';
import { setText } from '../draw/domWrites';
import { createInputsMemo } from '../draw/inputsMemo';
import { diffAttr, diffText } from '../draw/selectionWrites';
import { maskText } from './chartText';
import { linePath } from './linePath';
import { t } from '../../i18n/catalog';
import { localNumber } from '../format/localNumber';

interface Bar {
  readonly index: number;
  readonly value: number;
  readonly label: string;
  /** Whether the value label fits; the tooltip always holds the exact value. */
  readonly labelled: boolean;
}

/** Room for a level label above the tallest bar or below the deepest one, and per character of an upright one. */
const LABEL_ROOM = 16;
const CHAR_WIDTH = 6.5;
/** Upright labels may take at most this share of the plot's height each side, so that the bars keep the rest. */
const MAX_ROOM_SHARE = 0.38;
/** Bars narrower than this get their labels turned upright; narrower than MIN_LABEL_BAND, none. */
const UPRIGHT_BAND = 26;
const MIN_LABEL_BAND = 9;

/** The row of value labels under the axis, when reference masks take the room above the bars. */
const LABEL_ROW = 16;

/** The height a bar's value label needs beyond the bar's end. */
function labelRoom(label: string, band: number): number {
  return band >= UPRIGHT_BAND ? LABEL_ROOM : 6 + CHAR_WIDTH * label.length;
}

/**
 * The mask a_0 … a_K as bars from a zero baseline, each with its exact value as a tooltip and a fraction label;
 * reference masks (figures, sweeps, pins) are drawn over them as muted lines through circles, as in Figs. 4–5.
 */
export function createMaskChart(container: HTMLElement, dispatch?: Dispatch): View {
  const { params, plot, below, setExtraHeight, description } = createChartFrame(container, t('charts.mask.name'), t('charts.mask.title'));
  const axes = createChartAxes(plot, { x: 'k', y: 'aₖ' });
  const bars = plot.append('g').attr('class', 'mask-bars');
  const baseline = plot.append('line').attr('class', 'mask-baseline');
  const references = plot.append('g').attr('class', 'mask-overlays');
  const legend = below.append('g').attr('class', 'chart-legend');
  const paramsNode = params.node()!;
  const descriptionNode = description.node()!;
  // A custom mask's bars can be dragged (maskBarDrag.ts); the y range then holds still under the pointer.
  const drag = dispatch === undefined ? null : createBarDrag(container, bars.node()!, dispatch);
  let dragDomain: [number, number] | null = null;
  // A drag brings a new frame every step with the same mask: nothing here is redrawn then.
  const inputs = createInputsMemo();

  return {
    render(state, frame) {
      const { scheme } = state.design;
      const { computed } = state.teach.lessons;
      if (!inputs.changed([scheme, computed, frame === null, frame?.dilation, frame?.info.sum], [frame?.mask])) return;
      const mask = frame?.mask ?? new Float64Array(0);
      const K = mask.length - 1;
      setText(paramsNode, frame ? `a₀ … a${subscript(K)}, M = ${frame.dilation}, Σ = ${localNumber(frame.info.sum)}` : '');
      setText(descriptionNode, frame ? maskText(mask, frame.dilation, frame.info.sum) : t('charts.mask.none'));

      const overlays = frame === null ? [] : chartOverlays(state);
      const [low, high] = extentOf([mask, ...overlays.map((o) => o.series.mask)], 0, 0);
      const slots = Math.max(mask.length, ...overlays.map((o) => o.series.mask.length));
      const x = scaleBand(slots, [PLOT.left, PLOT.right], 0.2, 0.1);
      const band = x.bandwidth();
      const maxRoom = MAX_ROOM_SHARE * (PLOT.bottom - PLOT.top);
      // Reference masks draw circles above and below the bars, where the labels would be: the labels then go in a
      // row of their own under the axis (upright ones, which need the height, are left to the tooltips).
      const underAxis = overlays.length > 0;
      const data: Bar[] = Array.from(mask, (value, index) => {
        const label = coefficientLabel(value);
        const fits = underAxis ? band >= UPRIGHT_BAND : labelRoom(label, band) <= maxRoom;
        return { index, value, label, labelled: band >= MIN_LABEL_BAND && fits };
      });
      const room = (negative: boolean): number =>
        underAxis ? 0 : Math.max(0, ...data.filter((d) => d.labelled && d.value < 0 === negative).map((d) => labelRoom(d.label, band)));
      const fitted: [number, number] = [low, high === low ? low + 1 : high];
      dragDomain = drag?.active() && dragDomain ? [Math.min(dragDomain[0], fitted[0]), Math.max(dragDomain[1], fitted[1])] : fitted;
      const y = scaleLinear()
        .domain(dragDomain)
        .range([PLOT.bottom - room(true), PLOT.top + room(false)])
        .nice();
      const zero = y(0);
      const tickEvery = Math.max(1, Math.ceil(data.length / 11));

      axes.draw({
        x,
        y,
        xTicks: data.filter((d) => d.index % tickEvery === 0).map((d) => d.index),
        xFormat: (k) => `a${subscript(k)}`,
        yTicks: 4,
      });
      baseline.call(diffAttr, 'x1', () => PLOT.left).call(diffAttr, 'x2', () => PLOT.right).call(diffAttr, 'y1', () => zero).call(diffAttr, 'y2', () => zero);

      bars
        .selectAll<SVGGElement, Bar>('g.mask-coefficient')
        .data(data, (d) => String(d.index))
        .join((enter) => enter.append('g').attr('class', 'mask-coefficient').call(buildBar))
        .call(updateBar, { x, y, band, underAxis });
        drag?.update(state, y, bars.selectAll<SVGGElement, Bar>('g.mask-coefficient').nodes());
      drawReferences(references, overlays, (k) => (x(k) ?? 0) + band / 2, y);
      const labelRow = underAxis && data.some((d) => d.labelled) ? LABEL_ROW : 0;
      legend.call(diffAttr, 'transform', () => `translate(0, ${labelRow})`);
      setExtraHeight(labelRow + drawLegend(legend, overlayLegend(overlays, `${schemeParamsText(scheme)} (bars)`)));
    },
  };
}

function buildBar(bar: Selection<SVGGElement, Bar, SVGGElement, unknown>): void {
  bar.append('rect').attr('class', 'mask-bar').append('title');
  bar.append('text').attr('class', 'mask-label');
}

/** Where the bars go: the band scale x of the indices, the scale y of the values, the band width, and labels under the axis or not. */
interface BarLayout {
  readonly x: (index: number) => number | undefined;
  readonly y: (value: number) => number;
  readonly band: number;
  readonly underAxis: boolean;
}

function updateBar(bar: Selection<SVGGElement, Bar, SVGGElement, unknown>, { x, y, band, underAxis }: BarLayout): void {
  const zero = y(0);
  bar.call(diffAttr, 'data-index', (d) => String(d.index));
  bar
    .select<SVGRectElement>('rect')
    .call(diffAttr, 'class', (d) => (d.value < 0 ? 'mask-bar negative' : 'mask-bar'))
    .call(diffAttr, 'x', (d) => x(d.index) ?? 0)
    .call(diffAttr, 'width', () => band)
    .call(diffAttr, 'y', (d) => Math.min(zero, y(d.value)))
    // A zero coefficient keeps a hairline, so that its bar can still be found and hovered.
    .call(diffAttr, 'height', (d) => Math.max(0.5, Math.abs(y(d.value) - zero)))
    .select<SVGTitleElement>('title')
    .call(diffText, (d) => coefficientTitle(d.index, d.value));

  const upright = band < UPRIGHT_BAND;
  bar
    .select<SVGTextElement>('text')
    .call(diffAttr, 'hidden', (d) => (d.labelled ? null : ''))
    .call(diffAttr, 'text-anchor', (d) => (upright ? (d.value < 0 ? 'end' : 'start') : 'middle'))
    .call(diffAttr, 'dominant-baseline', () => (upright ? 'central' : null))
    .call(diffAttr, 'transform', (d) => {
      const cx = (x(d.index) ?? 0) + band / 2;
      // Under the tick labels, below the chart's own height.
      if (underAxis) return `translate(${cx}, ${PLOT.bottom + 44})`;
      const cy = d.value < 0 ? y(d.value) + (upright ? 3 : 12) : y(d.value) - (upright ? 3 : 4);
      return upright ? `translate(${cx}, ${cy}) rotate(-90)` : `translate(${cx}, ${cy})`;
    })
    .call(diffText, (d) => d.label);
}

/** Each reference mask as a line through circles at its coefficients (no <title>: the bars' titles name the live mask). */
function drawReferences(
  group: Selection<SVGGElement, unknown, null, undefined>,
  overlays: readonly ChartOverlay[],
  x: (index: number) => number,
  y: (value: number) => number,
): void {
  group
    .selectAll<SVGGElement, ChartOverlay>('g.mask-reference')
    .data(overlays)
    .join((enter) => {
      const reference = enter.append('g').attr('class', 'mask-reference');
      reference.append('path');
      return reference;
    })
    .call((reference) => reference.select<SVGPathElement>('path').call(diffAttr, 'class', (o) => specClass(o.series)).call(diffAttr, 'd', (o) => linePath(o.series.mask, x, y)))
    .each(function (o) {
      const reference = this as SVGGElement;
      const points = Array.from(o.series.mask);
      select(reference)
        .selectAll<SVGCircleElement, number>('circle')
        .data(points)
        .join((enter) => enter.append('circle').attr('class', 'overlay-point').attr('r', 2.2))
        .call(diffAttr, 'cx', (_, k) => x(k))
        .call(diffAttr, 'cy', (value) => y(value));
    });
}
