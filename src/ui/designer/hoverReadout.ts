import { select } from 'd3-selection';
import { curvature, curveLayout } from '../../core/index';
import type { AppState, Point } from '../../state/types';
import type { FrameResult } from '../../worker/protocol';
import type { PhiChartView } from '../charts/phiChart';
import { setAttr, setFlag, setText } from '../draw/domWrites';
import { createInputsMemo } from '../draw/inputsMemo';
import type { EditorView } from '../editor/editor';
import { toData, toScreen } from '../editor/viewTransform';
import type { Dispatch, View } from '../view';
import { phiArguments } from './phiArguments';
import { t } from '../../i18n/catalog';
import { nearestPoint } from './nearestPoint';
import { localDigits, pairText } from '../format/localNumber';

/** How near the curve, in screen pixels, the pointer must be for the readout to show. */
export const HOVER_PIXELS = 32;

/** What the readout shows at one drawn point of the curve. */
export interface CurveReading {
  readonly index: number;
  readonly t: number;
  readonly point: Point;
  readonly kappa: number;
  /** The arguments x of φ that take part in γ(t), with φ(x). */
  readonly phi: readonly Point[];
}

/** κ at drawn point i from its neighbours (one-sided at the ends of an open curve): the core's differences on three points. */
function curvatureAt(curve: ArrayLike<number>, i: number, closed: boolean): number {
  const n = Math.floor(curve.length / 2);
  if (n < 3) return Number.NaN;
  const first = closed ? i - 1 : Math.min(Math.max(i - 1, 0), n - 3);
  const xy = new Float64Array(6);
  for (let k = 0; k < 3; k++) {
    const j = (((first + k) % n) + n) % n;
    xy[2 * k] = curve[2 * j]!;
    xy[2 * k + 1] = curve[2 * j + 1]!;
  }
  return curvature(xy, false)[i - first]!;
}

/** The reading at the drawn point nearest to `pointer` (data units), or null when none lies within `reach`. */
export function readCurve(frame: FrameResult, state: AppState, pointer: Point, reach: number): CurveReading | null {
  const near = nearestPoint(frame.curve, pointer, reach);
  if (near === null) return null;
  const { closed } = state.design;
  // A frame that fell back to free ends (it says so in its warning) is laid out as free ends.
  const ends = !closed && state.design.ends === 'interpolate' && frame.warning === undefined ? 'interpolate' : 'free';
  let layout;
  try {
    layout = curveLayout(state.design.points.length, { coefficients: frame.mask, dilation: frame.dilation }, frame.level, closed, ends);
  } catch {
    // The frame is of an older design that this one's point count no longer fits: nothing to read until the next.
    return null;
  }
  const t = layout.domain[0] + near.index / layout.density;
  const support = layout.L;
  const { x, y } = frame.phi;
  const spacing = x.length > 1 ? (x[x.length - 1]! - x[0]!) / (x.length - 1) : 1;
  const phi = Number.isFinite(support) && support > 0
    ? phiArguments(t, support).map((u): Point => [u, y[Math.min(y.length - 1, Math.max(0, Math.round((u - x[0]!) / spacing)))] ?? 0])
    : [];
  const point: Point = [frame.curve[2 * near.index]!, frame.curve[2 * near.index + 1]!];
  return { index: near.index, t, point, kappa: curvatureAt(frame.curve, near.index, closed), phi };
}

const fixed = (value: number): string => localDigits(String(Number(value.toFixed(4)) + 0));
const significant = (value: number): string => localDigits(String(Number(value.toPrecision(4)) + 0));

/** The readout's line: "t = 1.2346 · γ(t) = (0.5123, 0.3012) · κ(t) = 2.346". */
export function readingText(reading: CurveReading): string {
  const kappa = Number.isFinite(reading.kappa) ? significant(reading.kappa) : t('editor.readout.undefined');
  return `t = ${fixed(reading.t)} · γ(t) = ${pairText(fixed(reading.point[0]), fixed(reading.point[1]))} · κ(t) = ${kappa}`;
}

/**
 * Hovering near the curve reads t, γ(t) and κ(t) at the nearest drawn point, marks that point on the curve and
 * φ's chart at every x = t − k that takes part. The pointer's position near the curve goes through the store like
 * any input.
 */
export function createHoverReadout(parent: HTMLElement, editor: EditorView, phiChart: PhiChartView, dispatch: Dispatch): View {
  const doc = parent.ownerDocument;
  const box = doc.createElement('p');
  box.className = 'hover-readout';
  box.hidden = true;
  parent.append(box);
  const layer = editor.screenLayer('readout');
  const svg = layer.ownerSVGElement!;
  const marker = select(layer).append('circle').attr('class', 'readout-marker').attr('r', 5).attr('display', 'none').node()!;
  const phiMarks = select(phiChart.markerLayer);
  const inputs = createInputsMemo();
  let shown: Point | null = null;

  const placeMarker = (): void => {
    if (shown === null) {
      setAttr(marker, 'display', 'none');
      return;
    }
    const [x, y] = toScreen(editor.transform(), shown);
    setAttr(marker, 'cx', x.toFixed(1));
    setAttr(marker, 'cy', y.toFixed(1));
    setAttr(marker, 'display', null);
  };
  editor.onTransform(placeMarker);

  // The frame and the hover point last drawn: a pointer that moves far from the curve, with nothing read out,
  // asks for nothing, so that moving the mouse over the editor does not redraw every view.
  let drawnFrame: FrameResult | null = null;
  let drawnHover: Point | null = null;
  const hover = (event: PointerEvent): void => {
    if (event.pointerType === 'touch' || event.buttons !== 0) return;
    const rect = svg.getBoundingClientRect();
    const t = editor.transform();
    const point = toData(t, [event.clientX - rect.left, event.clientY - rect.top]);
    const near = drawnFrame !== null && nearestPoint(drawnFrame.curve, point, HOVER_PIXELS / t.k) !== null;
    if (!near && drawnHover === null) return;
    // Without the event: a hover is not an input whose latency the probe should time.
    dispatch({ type: 'designer/hover', point: near ? point : null });
  };
  svg.addEventListener('pointermove', hover);
  for (const type of ['pointerleave', 'pointerdown'] as const) svg.addEventListener(type, () => dispatch({ type: 'designer/hover', point: null }));

  // Over the drawing's own foot, above whatever strip (the legend) stands under the canvas: read only while it shows.
  function clearOfLegend(): void {
    const under = parent.getBoundingClientRect().bottom - svg.getBoundingClientRect().bottom;
    box.style.setProperty('bottom', `${Math.max(0, Math.round(under)) + 8}px`);
  }

  function drawPhi(reading: CurveReading | null): void {
    const scales = phiChart.scales();
    const marks = reading === null || scales === null ? [] : reading.phi;
    const groups = phiMarks
      .selectAll<SVGGElement, Point>('g.phi-mark')
      .data(marks)
      .join((enter) => {
        const g = enter.append('g').attr('class', 'phi-mark');
        g.append('line');
        g.append('circle').attr('r', 3.5);
        return g;
      });
    if (scales === null) return;
    groups.select('line').attr('x1', (d) => scales.x(d[0])).attr('x2', (d) => scales.x(d[0])).attr('y1', scales.y(0)).attr('y2', (d) => scales.y(d[1]));
    groups.select('circle').attr('cx', (d) => scales.x(d[0])).attr('cy', (d) => scales.y(d[1]));
  }

  return {
    render(state, frame) {
      const { hover: pointer } = state.designer;
      drawnFrame = frame;
      drawnHover = pointer;
      const k = editor.transform().k;
      if (!inputs.changed([pointer, frame, k, state.design.closed, state.design.ends])) return;
      const reading = pointer === null || frame === null ? null : readCurve(frame, state, pointer, HOVER_PIXELS / k);
      shown = reading?.point ?? null;
      placeMarker();
      setFlag(box, 'hidden', reading === null);
      setText(box, reading === null ? '' : readingText(reading));
      if (reading !== null) clearOfLegend();
      drawPhi(reading);
    },
  };
}
