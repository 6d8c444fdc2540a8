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

  const items = (): HTMLLIElement[] =>
    Array.from(element.querySelectorAll<HTMLLIElement>('li[role="treeitem"]')).filter((li) => li.parentElement?.closest('li[aria-expanded="false"]') == null);
  const pathOf = (li: HTMLLIElement): number[] => (li.dataset.path ?? '0').split('.').map(Number);
  const byPath = (path: readonly number[]): HTMLLIElement | null => element.querySelector(`li[data-path="${path.join('.')}"]`);

  const focusItem = (li: HTMLLIElement, move = true): void => {
    for (const other of element.querySelectorAll('li[role="treeitem"]')) other.setAttribute('tabindex', '-1');
    li.setAttribute('tabindex', '0');
    active = pathOf(li);
    if (move) li.focus();
  };

  const build = (node: TreeNode, path: number[], level: number, size: number): HTMLLIElement => {
    const li = doc.createElement('li');
    li.setAttribute('role', 'treeitem');
    li.setAttribute('aria-level', String(level));
    li.setAttribute('aria-setsize', String(size));
    li.setAttribute('aria-posinset', String(path[path.length - 1]! + 1));
    li.setAttribute('tabindex', '-1');
    li.dataset.path = path.join('.');
    const text = doc.createElement('span');
    text.textContent = node.label;
    // Named by its own sentence: from its contents, an open item's name would hold all of its children's too.
    text.id = uniqueId('tree-item');
    li.setAttribute('aria-labelledby', text.id);
    li.append(text);
    if (node.children.length > 0) {
      li.setAttribute('aria-expanded', level === 1 ? 'true' : 'false');
      const group = doc.createElement('ul');
      group.setAttribute('role', 'group');
      node.children.forEach((child, k) => group.append(build(child, [...path, k], level + 1, node.children.length)));
      li.append(group);
    }
    return li;
  };

  element.addEventListener('click', (event) => {
    const li = (event.target as Element).closest<HTMLLIElement>('li[role="treeitem"]');
    if (li === null) return;
    event.stopPropagation();
    if (li.hasAttribute('aria-expanded')) li.setAttribute('aria-expanded', String(li.getAttribute('aria-expanded') !== 'true'));
    focusItem(li);
  });
  element.addEventListener('keydown', (event) => {
    const li = (event.target as Element).closest<HTMLLIElement>('li[role="treeitem"]');
    if (li === null || event.altKey || event.ctrlKey || event.metaKey) return;
    const visible = items();
    const at = visible.indexOf(li);
    const expanded = li.getAttribute('aria-expanded');
    const parent = li.parentElement?.closest<HTMLLIElement>('li[role="treeitem"]') ?? null;
    let next: HTMLLIElement | null | undefined = null;
    switch (event.key) {
      case 'ArrowDown': next = visible[at + 1]; break;
      case 'ArrowUp': next = visible[at - 1]; break;
      case 'Home': next = visible[0]; break;
      case 'End': next = visible[visible.length - 1]; break;
      case 'ArrowRight':
        if (expanded === 'false') li.setAttribute('aria-expanded', 'true');
        else if (expanded === 'true') next = li.querySelector<HTMLLIElement>('li[role="treeitem"]');
        break;
      case 'ArrowLeft':
        if (expanded === 'true') li.setAttribute('aria-expanded', 'false');
        else next = parent;
        break;
      case 'Enter':
      case ' ':
        if (expanded !== null) li.setAttribute('aria-expanded', String(expanded !== 'true'));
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
      element.replaceChildren(build(root, [0], 1, 1));
      for (const li of element.querySelectorAll<HTMLLIElement>('li[aria-expanded]')) if (open.has(li.dataset.path)) li.setAttribute('aria-expanded', 'true');
      // The item that had focus, or the nearest one up the tree that is still there.
      let path = active;
      let li = byPath(path);
      while (li === null && path.length > 1) [path, li] = [path.slice(0, -1), byPath(path.slice(0, -1))];
      focusItem(li ?? byPath([0])!, hadFocus);
    },
  };
}
