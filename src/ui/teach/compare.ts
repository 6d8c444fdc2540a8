import { defaultSweep, sweepParam, withSwept } from '../../state/figures/sweep';
import { schemeError } from '../../state/params';
import type { AppState } from '../../state/types';
import { parseNumberText } from '../../state/numberText';
import { schemeName, schemeParamsText } from '../format/scheme';
import { setAttr, setFlag, setText } from '../draw/domWrites';
import { createInputsMemo } from '../draw/inputsMemo';
import type { View } from '../view';
import { appendElement, block, setValue, textButton, uniqueId } from '../dom';
import type { TeachContext } from './context';
import { createOverlayLayer } from './overlayLayer';
import { t } from '../../i18n/catalog';
import { MAX_SWEEP } from '../../core/budgets';

export { activeOverlays, referenceSpecs } from './overlayLayer';

/** The h values typed in the sweep box, or why they cannot be swept for this scheme. */
export function parseSweepText(text: string, state: AppState): { readonly ok: true; readonly values: number[] } | { readonly ok: false; readonly error: string } {
  const { scheme } = state.design;
  const param = sweepParam(scheme);
  if (param === null) return { ok: false, error: t('teach.compare.aBSplineHas', { scheme: schemeName(scheme) }) };
  const parts = text.split(/[,;\s]+/).filter((part) => part !== '');
  if (parts.length === 0) return { ok: false, error: t('teach.compare.typeOneOrMore', { param }) };
  if (parts.length > MAX_SWEEP) return { ok: false, error: t('teach.compare.tooMany', { max: String(MAX_SWEEP), count: String(parts.length), param }) };
  const values: number[] = [];
  for (const part of parts) {
    const value = parseNumberText(part);
    if (value === undefined || !Number.isFinite(value)) return { ok: false, error: t('teach.compare.notANumber', { text: part.slice(0, 20) }) };
    const error = schemeError(withSwept(scheme, value));
    if (error !== null) return { ok: false, error: `${param} = ${part}: ${error}.` };
    values.push(value);
  }
  return { ok: true, values };
}

/** Pin (keep a scheme as a reference, drawn on the current polygon), Clear pins, Sweep h and its editable h values. */
export function createCompare(container: HTMLElement, context: TeachContext): View {
  const doc = container.ownerDocument;
  appendElement('h3', container, undefined, t('teach.compare.compare'));
  const row = block(container, 'compare-controls');
  textButton(row, t('teach.compare.pin'), 'compare-pin', (event) => {
    const { scheme } = context.getState().design;
    context.dispatch({ type: 'lessons/pin', scheme, label: `${schemeName(scheme)} ${schemeParamsText(scheme)}` }, event);
  });
  const clear = textButton(row, t('teach.compare.clearPins'), 'compare-clear', (event) => context.dispatch({ type: 'lessons/clearPins' }, event));
  const sweepButton = textButton(row, t('teach.compare.sweepH', { param: 'h' }), 'compare-sweep', (event) => {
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
  valuesLabel.textContent = t('teach.compare.sweepValues');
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

  const overlays = createOverlayLayer(context);
  const inputs = createInputsMemo();

  return {
    render(state) {
      const { pins, sweep } = state.teach.lessons;
      overlays.render(state, null);
      if (!inputs.changed([pins, sweep, state.design])) return;
      const { scheme } = state.design;
      const param = sweepParam(scheme);
      const sweepable = param !== null;
      setText(sweepButton, t('teach.compare.sweepH', { param: param ?? 'h' }));
      setFlag(clear, 'disabled', pins.length === 0);
      setFlag(sweepButton, 'disabled', !sweepable && sweep === null);
      setAttr(sweepButton, 'aria-pressed', String(sweep !== null));
      setFlag(values, 'disabled', !sweepable);
      if (doc.activeElement !== values && !typed) setValue(values, (sweep ?? (sweepable ? defaultSweep(scheme) : [])).join(', '));
      setText(note, sweep !== null ? t('teach.compare.sweeping', { values: sweep.join(', '), param: param ?? 'h' }) : sweepable ? t('teach.compare.typeHValuesAnd', { param: param ?? 'h' }) : t('teach.compare.aBSplineHas2', { scheme: schemeName(scheme) }));
    },
  };
}
