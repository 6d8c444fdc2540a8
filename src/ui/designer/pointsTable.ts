import { POINT_CAUSE } from '../../state/controlCause';
import { parseNumberText } from '../../state/numberText';
import { watchScrollEdges } from '../scrollEdges';
import type { AppState, Point } from '../../state/types';
import { setFlag, setText } from '../draw/domWrites';
import { historyKey } from '../shortcuts';
import { appendElement } from '../dom';
import { t } from '../../i18n/catalog';
import type { Dispatch, View } from '../view';

/** Rows drawn at first; a longer polygon shows the rest on request, so that 5000 points do not build 20 000 controls. */
export const FIRST_ROWS = 200;

interface Row {
  readonly element: HTMLTableRowElement;
  readonly cells: readonly [HTMLInputElement, HTMLInputElement];
  readonly up: HTMLButtonElement;
  readonly down: HTMLButtonElement;
  readonly remove: HTMLButtonElement;
  point: Point | null;
}

export interface PointsTableOptions {
  readonly dispatch: Dispatch;
  readonly getState: () => AppState;
  /** A paste into the table (or a cell) of text holding points; `row` is the cell's row, or null. */
  readonly onPaste: (text: string, row: number | null, event: ClipboardEvent) => void;
}

const AXIS_NAMES = ['abscissa', 'ordinate'] as const;

/**
 * The "Points" table: one row per control point, x and y editable in place (Enter or leaving the cell commits,
 * Escape restores), with buttons that move a point up or down the order or remove it. A paste of CSV lines
 * or an SVG path anywhere in it goes to onPaste.
 */
export function createPointsTable(parent: HTMLElement, options: PointsTableOptions): View {
  const { dispatch, getState } = options;
  const scroller = appendElement('div', parent, 'points-scroll');
  watchScrollEdges([scroller]);
  const table = appendElement('table', scroller, 'data-table points-table');
  // Focusable, so that a keyboard user can paste into the table itself.
  table.tabIndex = 0;
  // The card's heading says it is the Points; the caption still names the table for a screen reader.
  appendElement('caption', table, 'visually-hidden', t('designer.points'));
  const headRow = appendElement('tr', appendElement('thead', table));
  for (const [text, label] of [['#', t('points.point')], ['x', null], ['y', null], [t('points.order'), null]] as const) {
    const th = appendElement('th', headRow, undefined, text);
    th.scope = 'col';
    if (label !== null) th.setAttribute('aria-label', label);
  }
  const body = appendElement('tbody', table);
  const more = appendElement('button', parent, 'points-more');
  more.type = 'button';
  more.hidden = true;
  let showAll = false;
  more.addEventListener('click', () => {
    showAll = true;
    render(getState());
  });

  const rows: Row[] = [];
  const edited = new Set<HTMLInputElement>();
  let drawnSelected: number | null = null;
  let pendingFocus: { readonly row: number; readonly control: 'up' | 'down' } | null = null;

  const rowOf = (node: EventTarget | null): number | null => {
    const tr = node instanceof Element ? node.closest('tr[data-index]') : null;
    return tr === null ? null : Number(tr.getAttribute('data-index'));
  };

  function commit(index: number, event: Event): void {
    const row = rows[index];
    const point = getState().design.points[index];
    if (row === undefined || point === undefined || !row.cells.some((cell) => edited.has(cell))) return;
    const values = row.cells.map((cell, axis) => (edited.has(cell) ? parseNumberText(cell.value) : point[axis]));
    for (const cell of row.cells) edited.delete(cell);
    row.point = null;
    if (values.some((value) => value === undefined)) {
      dispatch({ type: 'notices/notify', kind: 'error', text: t('points.notChanged', { row: index + 1 }), cause: POINT_CAUSE }, event);
      render(getState());
      return;
    }
    dispatch({ type: 'design/movePoint', index, point: [values[0]!, values[1]!] }, event);
  }

  function addRow(index: number): Row {
    const element = appendElement('tr', body);
    element.dataset.index = String(index);
    const header = appendElement('th', element, undefined, String(index + 1));
    header.scope = 'row';
    const cells = AXIS_NAMES.map((name) => {
      const input = appendElement('input', appendElement('td', element));
      input.type = 'number';
      input.step = 'any';
      input.setAttribute('aria-label', t('points.cell', { row: index + 1, axis: name }));
      input.addEventListener('input', () => edited.add(input));
      input.addEventListener('keydown', (event) => {
        if (event.key === 'Enter') {
          event.preventDefault();
          commit(index, event);
        } else if (event.key === 'Escape' && edited.has(input)) {
          event.preventDefault();
          event.stopPropagation();
          for (const cell of rows[index]!.cells) edited.delete(cell);
          rows[index]!.point = null;
          render(getState());
        } else if (!edited.has(input) && historyKey(event) !== null) {
          event.preventDefault();
          dispatch({ type: historyKey(event)! }, event);
        }
      });
      return input;
    }) as unknown as [HTMLInputElement, HTMLInputElement];
    element.addEventListener('focusout', (event) => {
      if (!(event.relatedTarget instanceof Node && element.contains(event.relatedTarget))) commit(index, event);
    });
    const order = appendElement('td', element, 'points-order');
    const button = (text: string, label: string, onClick: (event: MouseEvent) => void): HTMLButtonElement => {
      const node = appendElement('button', order, undefined, text);
      node.type = 'button';
      node.setAttribute('aria-label', label);
      node.title = label;
      node.addEventListener('click', onClick);
      return node;
    };
    // A pending edit of the row is committed first, as its own step.
    const move = (to: number, control: 'up' | 'down') => (event: MouseEvent) => {
      commit(index, event);
      pendingFocus = { row: to, control };
      dispatch({ type: 'design/movePointTo', from: index, to }, event);
    };
    const up = button('↑', t('points.up', { row: index + 1 }), move(index - 1, 'up'));
    const down = button('↓', t('points.down', { row: index + 1 }), move(index + 1, 'down'));
    const remove = button('✕', t('points.delete', { row: index + 1 }), (event) => {
      commit(index, event);
      dispatch({ type: 'design/deletePoint', index }, event);
    });
    return { element, cells, up, down, remove, point: null };
  }

  table.addEventListener('focusin', (event) => {
    const index = rowOf(event.target);
    if (index !== null && index !== getState().selected) dispatch({ type: 'selection/select', index }, event);
  });
  table.addEventListener('paste', (event) => {
    const text = event.clipboardData?.getData('text/plain') ?? '';
    // One number pasted into a cell is an ordinary edit of that cell.
    if (event.target instanceof HTMLInputElement && parseNumberText(text) !== undefined) return;
    event.preventDefault();
    options.onPaste(text, rowOf(event.target), event);
  });

  function render(state: AppState): void {
    // A drag rewrites its point every frame; the table catches up when it ends (the x and y boxes follow live).
    if (state.history.gestureStart !== null && rows.length > 0) return;
    const { points } = state.design;
    const count = showAll ? points.length : Math.min(points.length, FIRST_ROWS);
    while (rows.length < count) rows.push(addRow(rows.length));
    while (rows.length > count) {
      const row = rows.pop()!;
      for (const cell of row.cells) edited.delete(cell);
      row.element.remove();
    }
    for (let i = 0; i < count; i++) {
      const row = rows[i]!;
      const point = points[i]!;
      if (row.point !== point) {
        row.point = point;
        row.cells.forEach((cell, axis) => {
          const value = String(point[axis]! + 0);
          if (!edited.has(cell) && cell.value !== value) cell.value = value;
        });
      }
      setFlag(row.up, 'disabled', i === 0);
      setFlag(row.down, 'disabled', i === points.length - 1);
      setFlag(row.remove, 'disabled', points.length <= 2);
    }
    if (state.selected !== drawnSelected) {
      rows[drawnSelected ?? -1]?.element.classList.remove('selected');
      rows[state.selected ?? -1]?.element.classList.add('selected');
      drawnSelected = state.selected;
    }
    setFlag(more, 'hidden', count === points.length);
    setText(more, t('points.showAll', { count: points.length }));
    if (pendingFocus !== null) {
      const row = rows[pendingFocus.row];
      const target = row === undefined ? null : pendingFocus.control === 'up' && !row.up.disabled ? row.up : row.down.disabled ? row.up : row.down;
      target?.focus({ preventScroll: false });
      pendingFocus = null;
    }
  }

  return { render };
}
