import { t, type MessageKey } from '../../i18n/catalog';
import type { AppState } from '../../state/types';
import { appendElement, textButton, uniqueId } from '../dom';
import { downloadText } from '../toolbar/download';
import type { DrawingPalette } from '../toolbar/svgDocument';
import type { CurveConversion, CurveSource } from './conversion';
import { createCurveConverter } from './convertClient';
import { curveCopyText, curveFileName, curveFileText, curveSourceOf } from './curveFile';
import { DEFAULT_CURVE_EXPORT, FORMATS, INCLUDES, MIME_TYPES, SIZE_UNITS, TOLERANCE_UNITS, type CurveExportOptions } from './options';
import { summaryText } from './summary';

export interface CurveExportDialog {
  open(): void;
  readonly element: HTMLDialogElement;
}

export interface CurveExportDialogOptions {
  readonly getState: () => AppState;
  readonly palette: () => DrawingPalette;
}

/** The conversion waits this long after an edit, so that typing a number converts once. */
const SETTLE_MS = 120;

function select<V extends string>(parent: HTMLElement, label: string, values: readonly V[], text: (value: V) => string): HTMLSelectElement {
  const node = appendElement('select', parent);
  node.id = uniqueId('curve-export');
  node.setAttribute('aria-label', label);
  for (const value of values) appendElement('option', node, undefined, text(value)).value = value;
  return node;
}

function numberInput(parent: HTMLElement, label: string): HTMLInputElement {
  const input = appendElement('input', parent);
  input.type = 'text';
  input.inputMode = 'decimal';
  input.id = uniqueId('curve-export');
  input.setAttribute('aria-label', label);
  return input;
}

/** A row: its label, then the controls it names. */
function row(grid: HTMLElement, label: string): { field: HTMLElement; label: HTMLLabelElement } {
  const name = appendElement('label', grid, 'curve-export-label', label);
  const field = appendElement('div', grid, 'curve-export-field');
  return { field, label: name };
}

/**
 * The modal "Export curve" dialog: Format, Tolerance and its unit, Size and its unit, Include; a live line with the
 * path's segment count and measured error; Download and Copy. The conversion runs a moment after each edit.
 */
export function createCurveExportDialog(parent: HTMLElement, options: CurveExportDialogOptions): CurveExportDialog {
  const doc = parent.ownerDocument;
  const win = doc.defaultView ?? window;
  let settings: CurveExportOptions = DEFAULT_CURVE_EXPORT;
  const dialog = appendElement('dialog', parent, 'curve-export');
  const heading = appendElement('h2', dialog, 'curve-export-heading', t('exportCurve.title'));
  heading.id = uniqueId('curve-export-title');
  dialog.setAttribute('aria-labelledby', heading.id);
  const grid = appendElement('div', dialog, 'curve-export-grid');

  const formatRow = row(grid, t('exportCurve.format'));
  const format = select(formatRow.field, t('exportCurve.format'), FORMATS, (f) => t(`exportCurve.format.${f}`));
  formatRow.label.htmlFor = format.id;
  const toleranceRow = row(grid, t('exportCurve.tolerance'));
  const tolerance = numberInput(toleranceRow.field, t('exportCurve.tolerance'));
  toleranceRow.label.htmlFor = tolerance.id;
  const toleranceUnit = select(toleranceRow.field, t('exportCurve.toleranceUnit'), TOLERANCE_UNITS, (u) => t(`exportCurve.toleranceUnit.${u}`));
  const sizeRow = row(grid, t('exportCurve.size'));
  const size = numberInput(sizeRow.field, t('exportCurve.size'));
  sizeRow.label.htmlFor = size.id;
  const sizeUnit = select(sizeRow.field, t('exportCurve.sizeUnit'), SIZE_UNITS, (u) => t(`exportCurve.sizeUnit.${u}`));
  const includeRow = row(grid, t('exportCurve.include'));
  const include = select(includeRow.field, t('exportCurve.include'), INCLUDES, (i) => t(`exportCurve.include.${i}`));
  includeRow.label.htmlFor = include.id;

  const summary = appendElement('p', dialog, 'curve-export-summary');
  summary.setAttribute('role', 'status');
  const line = appendElement('span', summary, 'curve-export-line');
  const kind = appendElement('span', summary, 'curve-export-kind');
  const note = appendElement('p', dialog, 'curve-export-note');
  note.setAttribute('aria-live', 'polite');
  const actions = appendElement('div', dialog, 'curve-export-actions');
  const converter = createCurveConverter();
  let ready: { key: string; conversion: CurveConversion; polyline: Float64Array | null } | null = null;
  let wanted = '';
  let timer: ReturnType<typeof setTimeout> | null = null;
  /** The conversion for the settings now, or null while it is being made or cannot be. */
  const current = (): { conversion: CurveConversion; polyline: Float64Array | null } | null => (ready !== null && ready.key === wanted ? ready : null);

  const download = textButton(actions, t('exportCurve.download'), 'curve-export-download', () => {
    const done = current();
    if (done === null) return;
    const text = curveFileText(done.conversion, settings, options.palette(), done.polyline);
    downloadText(doc, text, curveFileName(options.getState(), settings.format), MIME_TYPES[settings.format]);
  });
  const copy = textButton(actions, t('exportCurve.copy'), 'curve-export-copy', () => {
    const done = current();
    if (done === null) return;
    const { format } = settings;
    const text = curveCopyText(done.conversion, settings, options.palette(), done.polyline);
    win.navigator.clipboard.writeText(text).then(
      () => void (note.textContent = t(`exportCurve.copied.${format}`)),
      (error: unknown) => void (note.textContent = t('exportCurve.copyFailed', { reason: error instanceof Error ? error.message : String(error) })),
    );
  });
  textButton(actions, t('exportCurve.close'), 'curve-export-close', () => dialog.close());

  const setDisabled = (disabled: boolean): void => {
    download.disabled = disabled;
    copy.disabled = disabled;
  };
  const read = (input: HTMLInputElement, field: MessageKey): number | null => {
    const value = Number(input.value.trim().replace(',', '.'));
    const ok = input.value.trim() !== '' && Number.isFinite(value) && value > 0;
    input.setAttribute('aria-invalid', String(!ok));
    if (!ok) note.textContent = t('exportCurve.badNumber', { field: t(field) });
    return ok ? value : null;
  };
  // The format matters to the conversion only through DXF's polyline.
  const keyOf = (state: AppState, s: CurveExportOptions): string =>
    JSON.stringify([state.design.points, state.design.scheme, state.design.closed, state.design.ends, s.tolerance, s.toleranceUnit, s.size, s.sizeUnit, s.include, s.format === 'dxf']);
  const show = (): void => {
    const done = current();
    dialog.toggleAttribute('aria-busy', done === null && wanted !== '');
    setDisabled(done === null);
    if (done === null) return;
    const text = summaryText(done.conversion, settings.toleranceUnit);
    line.textContent = text.line;
    kind.textContent = text.kind;
    dialog.dataset.segments = String(done.conversion.path.segments.length / 8);
  };
  const start = (key: string, state: AppState): void => {
    let source: CurveSource;
    try {
      source = curveSourceOf(state);
    } catch (error) {
      wanted = '';
      return showFailure(error instanceof Error ? error.message : String(error));
    }
    const asked = settings;
    void converter.convert({ source, options: asked, polyline: asked.format === 'dxf' }).then((response) => {
      if (response === null || key !== wanted) return;
      if (!response.ok) {
        wanted = '';
        return showFailure(response.error);
      }
      ready = { key, conversion: response.conversion, polyline: response.polyline };
      show();
    });
  };
  const showFailure = (reason: string): void => {
    line.textContent = t('exportCurve.failed', { reason });
    kind.textContent = '';
    dialog.removeAttribute('aria-busy');
    setDisabled(true);
  };
  const update = (): void => {
    const tol = read(tolerance, 'exportCurve.tolerance');
    const length = read(size, 'exportCurve.size');
    copy.title = t(`exportCurve.copyTitle.${format.value as CurveExportOptions['format']}`);
    if (tol === null || length === null) {
      setDisabled(true);
      return;
    }
    note.textContent = '';
    settings = {
      format: format.value as CurveExportOptions['format'],
      tolerance: tol,
      toleranceUnit: toleranceUnit.value as CurveExportOptions['toleranceUnit'],
      size: length,
      sizeUnit: sizeUnit.value as CurveExportOptions['sizeUnit'],
      include: include.value as CurveExportOptions['include'],
    };
    const state = options.getState();
    const key = keyOf(state, settings);
    if (key === wanted) return show();
    wanted = key;
    if (current() !== null) return show();
    line.textContent = t('exportCurve.computing');
    kind.textContent = '';
    show();
    if (timer !== null) clearTimeout(timer);
    timer = setTimeout(() => {
      timer = null;
      if (key === wanted) start(key, state);
    }, SETTLE_MS);
  };
  for (const control of [format, toleranceUnit, sizeUnit, include]) control.addEventListener('change', update);
  for (const control of [tolerance, size]) control.addEventListener('input', update);

  return {
    element: dialog,
    open() {
      format.value = settings.format;
      tolerance.value = String(settings.tolerance);
      toleranceUnit.value = settings.toleranceUnit;
      size.value = String(settings.size);
      sizeUnit.value = settings.sizeUnit;
      include.value = settings.include;
      if (!dialog.open) dialog.showModal();
      update();
      format.focus();
    },
  };
}
