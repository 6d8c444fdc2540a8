import { uniqueId } from '../dom';
import type { TreeNode } from './describe';

/**
 * A description walked like a tree (the WAI-ARIA tree pattern, as Olli does): one tab stop, the focused item's; ↓ and ↑
 * move between visible items, → opens an item or goes to its first child, ← closes it or goes to its parent,
 * Home and End go to the first and last visible item, Enter and Space open or close.
 */
export interface TreeView {
  readonly element: HTMLUListElement;
  /** Shows `root` (its top item open); the focused item keeps its place when the tree has the same shape. */
  show(root: TreeNode): void;
}

export function createTreeView(doc: Document, label: string): TreeView {
  const element = doc.createElement('ul');
  element.className = 'nonvisual-tree';
  element.setAttribute('role', 'tree');
  element.setAttribute('aria-label', label);
  let active: number[] = [0];

  // The items are siblings, their nesting said by aria-level: an open item's visible text is then its own sentence
  // alone, as its name is, and not its children's too.
  const all = (): HTMLLIElement[] => Array.from(element.querySelectorAll<HTMLLIElement>('li[role="treeitem"]'));
  const items = (): HTMLLIElement[] => all().filter((li) => !li.hidden);
  const pathOf = (li: HTMLLIElement): number[] => (li.dataset.path ?? '0').split('.').map(Number);
  const byPath = (path: readonly number[]): HTMLLIElement | null => element.querySelector(`li[data-path="${path.join('.')}"]`);

  /** Hides every item under a closed one. */
  const reveal = (): void => {
    const closed: string[] = [];
    for (const li of all()) {
      const path = li.dataset.path ?? '0';
      li.hidden = closed.some((prefix) => path.startsWith(prefix));
      if (li.getAttribute('aria-expanded') === 'false') closed.push(`${path}.`);
    }
  };
  const setOpen = (li: HTMLLIElement, open: boolean): void => {
    li.setAttribute('aria-expanded', String(open));
    reveal();
  };

  const focusItem = (li: HTMLLIElement, move = true): void => {
    for (const other of all()) other.setAttribute('tabindex', '-1');
    li.setAttribute('tabindex', '0');
    active = pathOf(li);
    if (move) li.focus();
  };

  const build = (node: TreeNode, path: number[], level: number, size: number, into: HTMLLIElement[]): void => {
    const li = doc.createElement('li');
    li.setAttribute('role', 'treeitem');
    li.setAttribute('aria-level', String(level));
    li.setAttribute('aria-setsize', String(size));
    li.setAttribute('aria-posinset', String(path[path.length - 1]! + 1));
    li.setAttribute('tabindex', '-1');
    li.dataset.path = path.join('.');
    const text = doc.createElement('span');
    text.textContent = node.label;
    // Named by its sentence alone: the open-or-closed arrow before it is decoration.
    text.id = uniqueId('tree-item');
    li.setAttribute('aria-labelledby', text.id);
    li.append(text);
    into.push(li);
    if (node.children.length > 0) {
      li.setAttribute('aria-expanded', level === 1 ? 'true' : 'false');
      node.children.forEach((child, k) => build(child, [...path, k], level + 1, node.children.length, into));
    }
  };

  element.addEventListener('click', (event) => {
    const li = (event.target as Element).closest<HTMLLIElement>('li[role="treeitem"]');
    if (li === null) return;
    event.stopPropagation();
    if (li.hasAttribute('aria-expanded')) setOpen(li, li.getAttribute('aria-expanded') !== 'true');
    focusItem(li);
  });
  element.addEventListener('keydown', (event) => {
    const li = (event.target as Element).closest<HTMLLIElement>('li[role="treeitem"]');
    if (li === null || event.altKey || event.ctrlKey || event.metaKey) return;
    const visible = items();
    const at = visible.indexOf(li);
    const expanded = li.getAttribute('aria-expanded');
    const path = pathOf(li);
    let next: HTMLLIElement | null | undefined = null;
    switch (event.key) {
      case 'ArrowDown': next = visible[at + 1]; break;
      case 'ArrowUp': next = visible[at - 1]; break;
      case 'Home': next = visible[0]; break;
      case 'End': next = visible[visible.length - 1]; break;
      case 'ArrowRight':
        if (expanded === 'false') setOpen(li, true);
        else if (expanded === 'true') next = byPath([...path, 0]);
        break;
      case 'ArrowLeft':
        if (expanded === 'true') setOpen(li, false);
        else if (path.length > 1) next = byPath(path.slice(0, -1));
        break;
      case 'Enter':
      case ' ':
        if (expanded !== null) setOpen(li, expanded !== 'true');
        break;
      default:
        return;
    }
    event.preventDefault();
    event.stopPropagation();
    if (next) focusItem(next);
  });

  return {
    element,
    show(root) {
      const hadFocus = element.contains(doc.activeElement);
      const open = new Set(Array.from(element.querySelectorAll<HTMLLIElement>('li[aria-expanded="true"]'), (li) => li.dataset.path));
      const built: HTMLLIElement[] = [];
      build(root, [0], 1, 1, built);
      element.replaceChildren(...built);
      for (const li of element.querySelectorAll<HTMLLIElement>('li[aria-expanded]')) if (open.has(li.dataset.path)) li.setAttribute('aria-expanded', 'true');
      reveal();
      // The item that had focus, or the nearest one up the tree that is still there.
      let path = active;
      let li = byPath(path);
      while (li === null && path.length > 1) [path, li] = [path.slice(0, -1), byPath(path.slice(0, -1))];
      focusItem(li ?? byPath([0])!, hadFocus);
    },
  };
}
