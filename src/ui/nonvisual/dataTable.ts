import { t } from '../../i18n/catalog';
import { MAX_TABLE_ROWS } from '../../core/budgets';

export interface TableData {
  readonly caption: string;
  readonly headers: readonly string[];
  /** The number of rows there are; row(i) gives the cells of row i. */
  readonly count: number;
  row(i: number): readonly string[];
}

/** Which rows to show: all, or at most `max` at an even stride that keeps the last. */
export function shownRows(count: number, max = MAX_TABLE_ROWS): { indices: number[]; stride: number } {
  const stride = count <= max ? 1 : Math.ceil((count - 1) / (max - 1));
  const indices: number[] = [];
  for (let i = 0; i < count; i += stride) indices.push(i);
  if (count > 0 && indices[indices.length - 1] !== count - 1) indices.push(count - 1);
  return { indices, stride };
}

/** A real table with its caption and column headers (th scope=col), the first cell of each row its header (th scope=row). */
export function buildTable(doc: Document, data: TableData | null): HTMLElement[] {
  if (data === null || data.count === 0) {
    const empty = doc.createElement('p');
    empty.textContent = t('nonvisual.table.empty');
    return [empty];
  }
  const table = doc.createElement('table');
  table.className = 'nonvisual-table';
  table.createCaption().textContent = data.caption;
  const head = table.createTHead().insertRow();
  for (const header of data.headers) {
    const th = doc.createElement('th');
    th.scope = 'col';
    th.textContent = header;
    head.append(th);
  }
  const body = table.createTBody();
  const { indices, stride } = shownRows(data.count);
  for (const i of indices) {
    const tr = body.insertRow();
    data.row(i).forEach((text, c) => {
      const cell = doc.createElement(c === 0 ? 'th' : 'td');
      if (c === 0) cell.setAttribute('scope', 'row');
      cell.textContent = text;
      tr.append(cell);
    });
  }
  if (stride === 1) return [table];
  const note = doc.createElement('p');
  note.className = 'nonvisual-note';
  note.textContent = t('nonvisual.table.capped', { stride, count: data.count, shown: indices.length });
  return [table, note];
}
