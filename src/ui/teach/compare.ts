import { select } from 'd3-selection';
import { makeMask } from '../../core/index';
import { defaultSweep, sweepOverlays } from '../../state/figures/sweep';
import { phiLevel } from '../../state/level';
import type { OverlaySeries, OverlaySpec } from '../../state/teach/lessons';
import type { AppState, Design } from '../../state/types';
import type { FrameResult } from '../../worker/protocol';
import { schemeParamsText } from '../format/scheme';
import { overlayClass } from '../charts/overlays';
import { polylinePath } from '../editor/paths';
import { setAttr, setFlag, setText } from '../draw/domWrites';
import { createInputsMemo } from '../draw/inputsMemo';
import type { View } from '../view';
import { block, textButton } from '../dom';
import type { TeachContext } from './context';

/** Fewest points an overlay curve is drawn with; closed curves get n·M^J of them. */
const OVERLAY_POINTS = 512;
const MAX_OVERLAY_LEVEL = 10;

/** The overlays now asked for: the user's sweep of h when on, else the figure's. */
export function activeOverlays(state: AppState): readonly OverlaySpec[] {
  const { sweep, overlays } = state.teach.lessons;
  return sweep === null ? overlays : sweepOverlays(state.design.scheme, sweep);
}

/** The level at which overlay curves are computed: about OVERLAY_POINTS points, whatever the polygon. */
function overlayLevel(design: Design, M: number): number {
  let level = 0;
  while (level < MAX_OVERLAY_LEVEL && design.points.length * M ** level < OVERLAY_POINTS) level++;
  return level;
}

/** Pin (keep the live curve, φ and mask as a muted reference), Clear pins, and Sweep h (overlay several h). */
export function createCompare(container: HTMLElement, context: TeachContext): View {
  const heading = container.ownerDocument.createElement('h3');
  heading.textContent = 'Compare';
  container.append(heading);
  const row = block(container, 'compare-controls');
  let frame: FrameResult | null = null;
  textButton(row, 'Pin', 'compare-pin', (event) => {
    const state = context.getState();
    if (frame === null) return;
    const series: OverlaySeries = {
      scheme: state.design.scheme,
      style: 'dashed',
      weight: 'normal',
      label: schemeParamsText(state.design.scheme),
      curve: frame.curve.slice(),
      closed: state.design.closed,
      phi: { x: frame.phi.x.slice(), y: frame.phi.y.slice() },
      mask: frame.mask.slice(),
    };
    context.dispatch({ type: 'lessons/pin', series }, event);
  });
  const clear = textButton(row, 'Clear pins', 'compare-clear', (event) => context.dispatch({ type: 'lessons/clearPins' }, event));
  const sweepButton = textButton(row, 'Sweep h', 'compare-sweep', (event) => {
    const state = context.getState();
    const on = state.teach.lessons.sweep !== null;
    context.dispatch({ type: 'lessons/setSweep', sweep: on ? null : defaultSweep(state.design.scheme) }, event);
  });
  const note = block(container, 'compare-note', 'p');

  const layer = select(context.editor.dataLayer('compare'));
  let asked = '';
  let drawnPins: readonly OverlaySeries[] | null = null;
  let drawnComputed: readonly OverlaySeries[] | null = null;
  const inputs = createInputsMemo();

  // Whether the newest job sent asked for any series: its answer may still be on its way.
  let askedForSeries = false;

  function request(state: AppState): void {
    const specs = activeOverlays(state);
    const { design } = state;
    // With nothing to overlay, a job is needed only to clear old series or to outdate a job that asked for some;
    // otherwise every drag step would send one and dispatch its empty answer.
    if (specs.length === 0 && !askedForSeries && state.teach.lessons.computed.length === 0) return;
    askedForSeries = specs.length > 0;
    const key = JSON.stringify([specs, design.points, design.closed, design.ends]);
    if (key === asked) return;
    asked = key;
    let mask;
    try {
      mask = makeMask(design.scheme);
    } catch {
      return;
    }
    const input = {
      schemes: specs.map((spec) => spec.scheme),
      points: Float64Array.from(design.points.flat()),
      closed: design.closed,
      ends: design.ends,
      level: overlayLevel(design, mask.dilation),
      phiLevel: phiLevel(mask),
    };
    context.jobs.run('overlays', 'sweep', input, (result) => {
      if (!result.ok) {
        context.dispatch({ type: 'notify', kind: 'warning', text: `The overlays could not be computed: ${result.error}` });
        return;
      }
      const series = result.output.map((item, index) => ({ ...specs[index]!, curve: item.curve, closed: design.closed, phi: item.phi, mask: item.mask }));
      context.dispatch({ type: 'lessons/overlaysComputed', series });
    });
  }

  return {
    render(state, next) {
      frame = next;
      const { pins, computed, sweep, overlays } = state.teach.lessons;
      if (!inputs.changed([pins, computed, sweep, overlays, state.design])) return;
      const sweepable = state.design.scheme.family !== 'bspline';
      setFlag(clear, 'disabled', pins.length === 0);
      setFlag(sweepButton, 'disabled', !sweepable && sweep === null);
      setAttr(sweepButton, 'aria-pressed', String(sweep !== null));
      setText(note, sweep !== null && !sweepable ? 'A B-spline has no h to sweep: choose the Pitolli or GPP family.' : sweep !== null ? `Sweeping h = ${sweep.join(', ')}.` : '');
      request(state);
      if (pins === drawnPins && computed === drawnComputed) return;
      drawnPins = pins;
      drawnComputed = computed;
      const drawn = [...pins.map((series) => ({ series, kind: 'pin' as const })), ...computed.map((series) => ({ series, kind: 'overlay' as const }))];
      layer
        .selectAll<SVGPathElement, (typeof drawn)[number]>('path')
        .data(drawn)
        .join((enter) => enter.append('path').attr('vector-effect', 'non-scaling-stroke'))
        .attr('class', (d) => overlayClass(d.series.style, d.series.weight, d.kind))
        .attr('d', (d) => polylinePath(d.series.curve, d.series.closed));
    },
  };
}
