import { select, type Selection } from 'd3-selection';
import { paramSpecs, paramValue, parseParamInput, type ParamName, type ParamSpec } from '../../state/params';
import type { Scheme } from '../../state/types';
import { inputValueText } from '../../text/number';
import type { Dispatch, View } from '../view';
import type { AppState } from '../../state/types';
import type { FrameResult } from '../../worker/protocol';
import { setAttr, setFlag, setText } from '../draw/domWrites';
import { createInputsMemo } from '../draw/inputsMemo';
import { diffText } from '../draw/selectionWrites';
import { activeElementIn, setValue, uniqueId } from '../dom';
import { mayReplaceNumberText, SLIDER_KEYS, sliderValue } from './fieldSync';
import { t } from '../../i18n/catalog';
import { tpReasonText } from '../format/reasons';
import { localNumber } from '../format/localNumber';

interface Row {
  readonly spec: ParamSpec;
  readonly value: number;
  readonly scheme: Scheme;
}

/** Interaction state only: which slider is mid-gesture, which box holds typed text. Never the value itself. */
interface RowMemory {
  dragging: boolean;
  dirty: boolean;
  shown: number | undefined;
  error: string | null;
  /** The text last rejected, so that Enter followed by blur warns once. */
  rejected: string | null;
}

type RowSelection = Selection<HTMLDivElement, Row, HTMLDivElement, unknown>;

export interface SliderOptions {
  /** Added to each control's accessible name ("h (right)"), where a second set of sliders stands on the page. */
  readonly nameSuffix?: string;
}

/** The note beside a slider: the spec's own (its family says it in the page's language), else the plain range. */
export function noteText(spec: ParamSpec): string {
  if (spec.note !== undefined) return spec.note;
  const range = t('controls.range', { min: localNumber(spec.min), max: localNumber(spec.max) });
  return spec.integer ? t('controls.wholeNumber', { range }) : range;
}

/**
 * One slider and number box per parameter of the current scheme. A slider drag is one gesture
 * (gestureBegin … setParam … gestureCommit), so that it is one undo entry; a number box is checked
 * with parseParamInput on Enter or change and an invalid entry leaves the state alone.
 */
export function createParamSliders(parent: HTMLElement, dispatch: Dispatch, options: SliderOptions = {}): View {
  const named = (name: ParamName): string => `${name}${options.nameSuffix ?? ''}`;
  const list = select(parent).append('div').attr('class', 'params');
  const stem = uniqueId('param');
  const memories = new Map<ParamName, RowMemory>();
  // Bumped whenever interaction changes a row's memory, which decides what render may write.
  let touched = 0;
  const inputs = createInputsMemo();
  const memory = (name: ParamName): RowMemory => {
    let m = memories.get(name);
    if (m === undefined) {
      m = { dragging: false, dirty: false, shown: undefined, error: null, rejected: null };
      memories.set(name, m);
    }
    return m;
  };
  const ids = (name: ParamName) => ({
    slider: `${stem}-${name}`,
    note: `${stem}-${name}-note`,
    error: `${stem}-${name}-error`,
  });

  const begin = (name: ParamName, event: Event): void => {
    touched++;
    const m = memory(name);
    if (m.dragging) return;
    m.dragging = true;
    dispatch({ type: 'history/gestureBegin' }, event);
  };
  const end = (name: ParamName, event: Event, type: 'history/gestureCommit' | 'history/gestureCancel'): void => {
    touched++;
    const m = memory(name);
    if (!m.dragging) return;
    m.dragging = false;
    dispatch({ type }, event);
  };

  const commitText = (row: Row, input: HTMLInputElement, event: Event): void => {
    touched++;
    const m = memory(row.spec.name);
    if (!m.dirty) return;
    // The browser reports text it cannot read as a number as an empty value; say what really happened.
    const result = input.validity.badInput
      ? { ok: false as const, error: t('controls.notANumber', { name: row.spec.name }) }
      : parseParamInput(row.scheme, row.spec.name, input.value);
    if (result.ok) {
      m.dirty = false;
      m.error = null;
      m.rejected = null;
      showError(input, row.spec.name);
      // The box holds a number again: its earlier complaint goes.
      dispatch({ type: 'notices/resolve', cause: `param-${row.spec.name}` }, event);
      dispatch({ type: 'design/setParam', name: row.spec.name, value: result.value }, event);
      return;
    }
    m.error = result.error;
    showError(input, row.spec.name);
    if (m.rejected !== input.value) {
      m.rejected = input.value;
      dispatch({ type: 'notices/notify', kind: 'warning', text: result.error, cause: `param-${row.spec.name}` }, event);
    }
  };

  const showError = (input: HTMLInputElement, name: ParamName): void => {
    const m = memory(name);
    const message = input.parentElement?.querySelector<HTMLElement>('.param-error');
    const { note, error } = ids(name);
    input.setAttribute('aria-invalid', String(m.error !== null));
    input.setAttribute('aria-describedby', m.error === null ? note : `${error} ${note}`);
    if (message) {
      message.textContent = m.error ?? '';
      setFlag(message, 'hidden', m.error === null);
    }
  };

  const build = (row: RowSelection): void => {
    row.attr('class', 'param').attr('data-param', (d) => d.spec.name);
    row.append('label')
      .attr('class', 'param-name')
      .attr('for', (d) => ids(d.spec.name).slider)
      .text((d) => d.spec.name);
    row.append('input')
      .attr('class', 'param-slider')
      .attr('type', 'range')
      .attr('id', (d) => ids(d.spec.name).slider)
      .attr('aria-label', options.nameSuffix === undefined ? null : (d) => named(d.spec.name))
      .attr('aria-describedby', (d) => ids(d.spec.name).note)
      .on('pointerdown', (event: PointerEvent, d) => begin(d.spec.name, event))
      .on('keydown', (event: KeyboardEvent, d) => {
        if (event.key === 'Escape') end(d.spec.name, event, 'history/gestureCancel');
        else if (SLIDER_KEYS.has(event.key)) begin(d.spec.name, event);
      })
      .on('input', function (event: Event, d) {
        const value = sliderValue(this.value, d.spec.integer);
        if (value !== null) dispatch({ type: 'design/setParam', name: d.spec.name, value }, event);
      })
      .on('change pointerup pointercancel blur', (event: Event, d) => end(d.spec.name, event, 'history/gestureCommit'));
    row.append('input')
      .attr('class', 'param-number')
      .attr('type', 'number')
      .attr('inputmode', 'decimal')
      .attr('aria-label', (d) => t('controls.valueOf', { name: named(d.spec.name) }))
      .attr('aria-describedby', (d) => ids(d.spec.name).note)
      .on('input', (_event: Event, d) => {
        touched++;
        const m = memory(d.spec.name);
        m.dirty = true;
        m.rejected = null;
      })
      .on('keydown', function (event: KeyboardEvent, d) {
        if (event.key === 'Enter') commitText(d, this, event);
      })
      .on('change', function (event: Event, d) {
        commitText(d, this, event);
      });
    row.append('span').attr('class', 'param-note').attr('id', (d) => ids(d.spec.name).note);
    row.append('span')
      .attr('class', 'param-error')
      .attr('id', (d) => ids(d.spec.name).error)
      .property('hidden', true);
  };

  const setRange = (input: HTMLInputElement, spec: ParamSpec): void => {
    // min and max first: the browser clamps the value to them.
    setAttr(input, 'min', String(spec.min));
    setAttr(input, 'max', String(spec.max));
    setAttr(input, 'step', String(spec.step));
  };

  const update = (row: RowSelection): void => {
    row.select<HTMLInputElement>('.param-slider').each(function (d) {
      setRange(this, d.spec);
      if (!memory(d.spec.name).dragging) setValue(this, String(d.value));
    });
    row.select<HTMLInputElement>('.param-number').each(function (d) {
      const m = memory(d.spec.name);
      setRange(this, d.spec);
      const focused = activeElementIn(this) === this;
      if (mayReplaceNumberText(m, d.value, focused)) {
        setValue(this, inputValueText(d.value));
        if (m.dirty || m.error !== null) {
          m.dirty = false;
          m.error = null;
          m.rejected = null;
          showError(this, d.spec.name);
        }
      }
      m.shown = d.value;
    });
    row.select<HTMLElement>('.param-note').call(diffText, (d) => noteText(d.spec));
  };

  // Beside the parameter that left the range a paper proves: the shape results then no longer hold by theorem.
  const outside = list.append('p').attr('class', 'param-warning').attr('role', 'status').property('hidden', true);
  const showOutside = (state: AppState, frame: FrameResult | null): void => {
    const tp = frame?.info.totalPositivity;
    const text = tp !== undefined && !tp.proven && paramValue(state.design.scheme, 'h') !== undefined
      ? t('controls.outsideProven', { reason: tpReasonText(tp).replace(/\.$/, '') })
      : '';
    const row = list.select<HTMLDivElement>('div.param[data-param="h"]').node();
    const node = outside.node()!;
    if (row !== null && node.previousElementSibling !== row) row.after(node);
    setFlag(node, 'hidden', text === '');
    setText(node, text);
  };

  return {
    render(state, frame) {
      const scheme = state.design.scheme;
      const focused = activeElementIn(parent);
      if (!inputs.changed([scheme, touched, focused])) {
        showOutside(state, frame);
        return;
      }
      const rows: Row[] = [];
      for (const spec of paramSpecs(scheme)) {
        const value = paramValue(scheme, spec.name);
        if (value !== undefined) rows.push({ spec, value, scheme });
      }
      list
        .selectAll<HTMLDivElement, Row>('div.param')
        .data(rows, (d) => d.spec.name)
        .join(
          (enter) => enter.append('div').call(build),
          (same) => same,
          (exit) => exit.each((d) => memories.delete(d.spec.name)).remove(),
        )
        .call(update)
        .order();
      showOutside(state, frame);
    },
  };
}
