import { t, type MessageKey } from '../../i18n/catalog';
import { buildTable, type TableData } from './dataTable';
import type { TreeNode } from './describe';
import { createTreeView } from './treeView';

export interface ChartBarNames {
  readonly group: MessageKey;
  readonly listen: MessageKey;
  readonly describe: MessageKey;
  readonly table: MessageKey;
  readonly tree: MessageKey;
}

export interface ChartBarOptions {
  readonly names: ChartBarNames;
  /** Where the buttons go, and where the description and the table open (under the chart). */
  readonly bar: HTMLElement;
  readonly panel: HTMLElement;
  /** The chart itself: focusable, and L on it listens. */
  readonly chart: Element;
  listen(): void;
  tree(): TreeNode;
  table(): TableData | null;
}

export interface ChartBar {
  /** Draws the open description and table again, from what the chart shows now. */
  refresh(): void;
}

/** A toggle button: aria-expanded says whether what it controls is open. */
function toggle(doc: Document, label: string, controls: HTMLElement): HTMLButtonElement {
  const button = doc.createElement('button');
  button.type = 'button';
  button.className = 'nonvisual-button';
  button.textContent = label;
  button.setAttribute('aria-expanded', 'false');
  button.setAttribute('aria-controls', controls.id);
  return button;
}

let count = 0;

/**
 * Listen, Describe and Data table for one chart: Listen plays its trace (so does L on the focused chart), Describe
 * opens its description as a tree, Data table its numbers as a table. Both stay drawn from the newest frame while open.
 */
export function createChartBar(options: ChartBarOptions): ChartBar {
  const doc = options.bar.ownerDocument;
  const { names } = options;
  count += 1;
  const group = doc.createElement('div');
  group.className = 'nonvisual-bar';
  group.setAttribute('role', 'group');
  group.setAttribute('aria-label', t(names.group));
  const describeBox = doc.createElement('div');
  describeBox.className = 'nonvisual-describe';
  describeBox.id = `ripplet-nonvisual-describe-${count}`;
  describeBox.hidden = true;
  const help = doc.createElement('p');
  help.className = 'nonvisual-help';
  help.textContent = t('nonvisual.tree.help');
  const tree = createTreeView(doc, t(names.tree));
  describeBox.append(help, tree.element);
  const tableBox = doc.createElement('div');
  tableBox.className = 'nonvisual-table-box';
  tableBox.id = `ripplet-nonvisual-table-${count}`;
  tableBox.hidden = true;
  // A box that scrolls is a keyboard stop of its own, named, so that its rows can be scrolled without a pointer.
  tableBox.tabIndex = 0;
  tableBox.setAttribute('role', 'region');
  tableBox.setAttribute('aria-label', t(names.table));

  const listen = doc.createElement('button');
  listen.type = 'button';
  listen.className = 'nonvisual-button';
  listen.textContent = t(names.listen);
  listen.addEventListener('click', () => options.listen());
  const describe = toggle(doc, t(names.describe), describeBox);
  const table = toggle(doc, t(names.table), tableBox);
  group.append(listen, describe, table);
  options.bar.append(group);
  options.panel.append(describeBox, tableBox);

  const refresh = (): void => {
    if (!describeBox.hidden) tree.show(options.tree());
    if (!tableBox.hidden) tableBox.replaceChildren(...buildTable(doc, options.table()));
  };
  const flip = (button: HTMLButtonElement, box: HTMLElement): void => {
    const open = box.hidden;
    box.hidden = !open;
    // Marks an open box for the layout (nonvisual.css): the stage scrolls rather than squeeze the drawing.
    box.classList.toggle('nonvisual-open', open);
    button.setAttribute('aria-expanded', String(open));
    refresh();
    if (open) box.scrollIntoView?.({ block: 'nearest' });
  };
  describe.addEventListener('click', () => flip(describe, describeBox));
  table.addEventListener('click', () => flip(table, tableBox));

  options.chart.setAttribute('tabindex', '0');
  options.chart.addEventListener('keydown', (event) => {
    const key = event as KeyboardEvent;
    if (key.key.toLowerCase() !== 'l' || key.ctrlKey || key.metaKey || key.altKey) return;
    key.preventDefault();
    key.stopPropagation();
    options.listen();
  });
  return { refresh };
}
