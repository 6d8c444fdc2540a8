import { setPointsError } from '../../state/actions/setPoints';
import { formatPointsCsv } from '../../state/points/csv';
import { looksLikePath, pointsFromText, type Imported } from '../../state/points/text';
import { t } from '../../i18n/catalog';
import { createImportedPanel } from './importedPanel';
import type { AppState, Point } from '../../state/types';
import { setText } from '../draw/domWrites';
import { block, textButton, uniqueId } from '../dom';
import type { Dispatch, View } from '../view';
import { spokenPoint } from '../editor/handleLabel';
import { createPointsTable } from './pointsTable';

export interface PointsPanelOptions {
  readonly dispatch: Dispatch;
  readonly getState: () => AppState;
  /** Frames the points in the editor, after a paste or an import has replaced them. */
  readonly fit: () => void;
}

/**
 * The Points card: the table, a text box for CSV lines or an SVG path (for phones, where nothing else takes a
 * paste), Open SVG file and Copy as CSV. Every refusal names what is wrong and changes nothing.
 */
export function createPointsPanel(card: HTMLElement, options: PointsPanelOptions): View {
  const { dispatch, getState } = options;
  const doc = card.ownerDocument;
  const status = block(card, 'points-status', 'p');
  status.setAttribute('role', 'status');
  const alert = block(card, 'points-alert', 'p');
  alert.setAttribute('role', 'alert');
  let fitFor: readonly Point[] | null = null;
  let lastFit: AppState['designer']['fit'] = null;

  const say = (text: string, isError: boolean): void => {
    setText(isError ? alert : status, text);
    setText(isError ? status : alert, '');
  };

  function apply(imported: Imported, row: number | null, event: Event): void {
    if (!imported.ok) return say(imported.error, true);
    if ('path' in imported) {
      dispatch({ type: 'designer/importPath', path: imported.path }, event);
      return say(imported.note, false);
    }
    const state = getState();
    const [only] = imported.points;
    if (row !== null && imported.points.length === 1 && only !== undefined) {
      dispatch({ type: 'design/movePoint', index: row, point: only }, event);
      return say(t('points.rowSet', { row: row + 1, point: spokenPoint(getState().design.points[row] ?? only) }), false);
    }
    const closed = imported.closed ?? state.design.closed;
    const error = setPointsError(state.design, imported.points, closed);
    if (error !== null) return say(t('points.notSet', { reason: error }), true);
    dispatch({ type: 'design/setPoints', points: imported.points, closed }, event);
    fitFor = getState().design.points;
    say(t('points.set', { count: imported.points.length, from: imported.from }), false);
  }

  const table = createPointsTable(card, {
    dispatch,
    getState,
    onPaste: (text, row, event) => apply(pointsFromText(text), looksLikePath(text) ? null : row, event),
  });
  const axes = block(card, 'points-axes', 'p');
  axes.textContent = t('curvesIn.yUpTable');
  card.append(status, alert);

  const form = doc.createElement('form');
  form.className = 'points-form';
  const textId = uniqueId('points-text');
  const label = doc.createElement('label');
  label.htmlFor = textId;
  label.textContent = t('points.textLabel');
  const text = doc.createElement('textarea');
  text.id = textId;
  text.rows = 3;
  text.spellcheck = false;
  text.placeholder = t('points.placeholder');
  const actions = block(form, 'points-actions');
  form.prepend(label, text);
  const submit = doc.createElement('button');
  submit.type = 'submit';
  submit.textContent = t('points.setButton');
  actions.append(submit);
  form.addEventListener('submit', (event) => {
    event.preventDefault();
    apply(pointsFromText(text.value), null, event);
  });
  const file = doc.createElement('input');
  file.type = 'file';
  file.accept = '.svg,image/svg+xml';
  file.hidden = true;
  textButton(actions, t('points.openSvg'), 'points-open', () => file.click());
  file.addEventListener('change', (event) => {
    const chosen = file.files?.[0];
    file.value = '';
    // The SVG reader loads with the first file.
    if (chosen !== undefined) void import('./svgFile').then(({ pointsFromSvgFile }) => pointsFromSvgFile(chosen)).then((imported) => apply(imported, null, event));
  });
  textButton(actions, t('points.copyCsv'), 'points-copy', () => {
    const csv = formatPointsCsv(getState().design.points);
    text.value = csv;
    const clipboard = doc.defaultView?.navigator.clipboard;
    if (clipboard === undefined) return say(t('points.inTextBox'), false);
    clipboard.writeText(csv).then(
      () => say(t('points.copied', { count: getState().design.points.length }), false),
      () => say(t('points.copyRefused'), false),
    );
  });
  actions.append(file);
  card.append(form);
  const imported = createImportedPanel(card, dispatch);

  return {
    render(state, frame) {
      table.render(state, frame);
      imported.render(state, frame);
      // The editor has drawn the new points by now (it renders first): frame them.
      // A new fit of a control polygon is framed as set points are: it may lie far from the old view.
      const report = state.designer.fit;
      const fitted = report !== lastFit && report !== null && report.points === state.design.points;
      lastFit = report;
      if ((fitFor !== null && state.design.points === fitFor) || fitted) options.fit();
      fitFor = null;
    },
  };
}
