import { select } from 'd3-selection';
import { makeMask } from '../../core/index';
import { MAX_SWEEP } from '../../state/hash';
import { defaultSweep, sweepOverlays } from '../../state/figures/sweep';
import { phiLevel } from '../../state/level';
import { schemeError } from '../../state/params';
import type { OverlaySpec } from '../../state/teach/lessons';
import type { AppState, Design } from '../../state/types';
import { parseNumberText } from '../../state/numberText';
import { schemeName, schemeParamsText } from '../format/scheme';
import { specClass } from '../charts/overlays';
import { polylinePath } from '../editor/paths';
import { setAttr, setFlag, setText } from '../draw/domWrites';
import { createInputsMemo } from '../draw/inputsMemo';
import type { View } from '../view';
import { appendElement, block, setValue, textButton, uniqueId } from '../dom';
import type { TeachContext } from './context';

/** Fewest points an overlay curve is drawn with; closed curves get n·M^J of them. */
const OVERLAY_POINTS = 512;
const MAX_OVERLAY_LEVEL = 10;
/** The notice about overlays that could not be computed: one at a time, gone once they are. */
const CAUSE = 'overlays';

/** The overlays now asked for: the user's sweep of h when on, else the figure's. */
export function activeOverlays(state: AppState): readonly OverlaySpec[] {
  const { sweep, overlays } = state.teach.lessons;
  return sweep === null ? overlays : sweepOverlays(state.design.scheme, sweep);
}

/** Every reference series to compute for the current polygon: the pins, then the figure's or the sweep's series. */
export function referenceSpecs(state: AppState): readonly OverlaySpec[] {
  return [...state.teach.lessons.pins, ...activeOverlays(state)];
}

/** The level at which overlay curves are computed: about OVERLAY_POINTS points, whatever the polygon. */
function overlayLevel(design: Design, M: number): number {
  let level = 0;
  while (level < MAX_OVERLAY_LEVEL && design.points.length * M ** level < OVERLAY_POINTS) level++;
  return level;
}

/** The h values typed in the sweep box, or why they cannot be swept for this scheme. */
export function parseSweepText(text: string, state: AppState): { readonly ok: true; readonly values: number[] } | { readonly ok: false; readonly error: string } {
  const { scheme } = state.design;
  if (scheme.family === 'bspline') return { ok: false, error: 'A B-spline has no h to sweep: choose the Pitolli or GPP family.' };
  if (scheme.family === 'custom') return { ok: false, error: 'A custom mask has no h to sweep: choose the Pitolli or GPP family.' };
  const parts = text.split(/[,;\s]+/).filter((part) => part !== '');
  if (parts.length === 0) return { ok: false, error: 'Type one or more h values, separated by commas.' };
  if (parts.length > MAX_SWEEP) return { ok: false, error: `At most ${MAX_SWEEP} h values can be swept, not ${parts.length}.` };
  const values: number[] = [];
  for (const part of parts) {
    const value = parseNumberText(part);
    if (value === undefined || !Number.isFinite(value)) return { ok: false, error: `'${part.slice(0, 20)}' is not a number.` };
    const error = schemeError({ ...scheme, h: value });
    if (error !== null) return { ok: false, error: `h = ${part}: ${error}.` };
    values.push(value);
  }
  return { ok: true, values };
}

/** Pin (keep a scheme as a reference, drawn on the current polygon), Clear pins, Sweep h and its editable h values. */
export function createCompare(container: HTMLElement, context: TeachContext): View {
  const doc = container.ownerDocument;
  appendElement('h3', container, undefined, 'Compare');
  const row = block(container, 'compare-controls');
  textButton(row, 'Pin', 'compare-pin', (event) => {
    const { scheme } = context.getState().design;
    context.dispatch({ type: 'lessons/pin', scheme, label: `${schemeName(scheme)} ${schemeParamsText(scheme)}` }, event);
  });
  const clear = textButton(row, 'Clear pins', 'compare-clear', (event) => context.dispatch({ type: 'lessons/clearPins' }, event));
  const sweepButton = textButton(row, 'Sweep h', 'compare-sweep', (event) => {
    const state = context.getState();
    const on = state.teach.lessons.sweep !== null;
    context.dispatch({ type: 'lessons/setSweep', sweep: on ? null : defaultSweep(state.design.scheme) }, event);
  });
  const field = block(container, 'field compare-values');
  const valuesLabel = doc.createElement('label');
  const values = doc.createElement('input');
  values.type = 'text';
  values.id = uniqueId('sweep-values');
  values.spellcheck = false;
  values.autocomplete = 'off';
  values.inputMode = 'decimal';
  valuesLabel.htmlFor = values.id;
  valuesLabel.textContent = 'Sweep values';
  field.append(valuesLabel, values);
  const valuesError = block(container, 'compare-error', 'p');
  valuesError.id = uniqueId('sweep-error');
  values.setAttribute('aria-describedby', valuesError.id);
  const note = block(container, 'compare-note', 'p');
  let typed = false;

  const commitValues = (event: Event): void => {
    const state = context.getState();
    const parsed = parseSweepText(values.value, state);
    typed = !parsed.ok;
    values.setAttribute('aria-invalid', String(!parsed.ok));
    setText(valuesError, parsed.ok ? '' : parsed.error);
    if (parsed.ok) context.dispatch({ type: 'lessons/setSweep', sweep: parsed.values }, event);
  };
  values.addEventListener('change', commitValues);
  values.addEventListener('keydown', (event) => {
    if (event.key === 'Enter') commitValues(event);
  });
  values.addEventListener('input', () => {
    typed = true;
  });

  const layer = select(context.editor.dataLayer('compare'));
  let asked = '';
  const inputs = createInputsMemo();
  // Whether the newest job sent asked for any series: its answer may still be on its way.
  let askedForSeries = false;

  function request(state: AppState): void {
    const { design } = state;
    const specs = referenceSpecs(state).filter((spec) => schemeError(spec.scheme) === null);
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
        context.dispatch({ type: 'notify', kind: 'warning', text: `The overlays could not be computed: ${result.error}`, cause: CAUSE });
        context.dispatch({ type: 'lessons/overlaysComputed', series: [] });
        return;
      }
      context.dispatch({ type: 'resolve', cause: CAUSE });
      const series = result.output.map((item, index) => ({ ...specs[index]!, curve: item.curve, closed: design.closed, phi: item.phi, mask: item.mask }));
      context.dispatch({ type: 'lessons/overlaysComputed', series });
    });
  }

  return {
    render(state) {
      const { pins, computed, sweep, overlays } = state.teach.lessons;
      if (!inputs.changed([pins, computed, sweep, overlays, state.design])) return;
      const { scheme } = state.design;
      const sweepable = scheme.family !== 'bspline';
      setFlag(clear, 'disabled', pins.length === 0);
      setFlag(sweepButton, 'disabled', !sweepable && sweep === null);
      setAttr(sweepButton, 'aria-pressed', String(sweep !== null));
      setFlag(values, 'disabled', !sweepable);
      if (doc.activeElement !== values && !typed) setValue(values, (sweep ?? (sweepable ? defaultSweep(scheme) : [])).join(', '));
      setText(note, sweep !== null ? `Sweeping h = ${sweep.join(', ')}: type other values above and press Enter.` : sweepable ? 'Type h values and press Enter to sweep them.' : 'A B-spline has no h to sweep.');
      request(state);
      layer
        .selectAll<SVGPathElement, (typeof computed)[number]>('path')
        .data(computed)
        .join((enter) => enter.append('path').attr('vector-effect', 'non-scaling-stroke'))
        .attr('class', (series) => specClass(series))
        .attr('d', (series) => polylinePath(series.curve, series.closed));
    },
  };
}
