// @vitest-environment happy-dom
import { describe, expect, it } from 'vitest';
import { createTreeView } from '../../../../src/ui/nonvisual/treeView';
import type { TreeNode } from '../../../../src/ui/nonvisual/describe';

const leaf = (label: string): TreeNode => ({ label, children: [] });
const root: TreeNode = {
  label: 'Summary',
  children: [
    { label: 'Arc 1', children: [leaf('Point 1a'), leaf('Point 1b')] },
    { label: 'Arc 2', children: [leaf('Point 2a')] },
  ],
};

const press = (key: string): void => {
  document.activeElement!.dispatchEvent(new KeyboardEvent('keydown', { key, bubbles: true }));
};
const focusedName = (): string | null => {
  const id = document.activeElement?.getAttribute('aria-labelledby');
  return id ? document.getElementById(id)!.textContent : null;
};

describe('the description tree', () => {
  it('is a tree of treeitems with levels and positions, the summary open, one tab stop', () => {
    const tree = createTreeView(document, 'Description of the curve');
    document.body.replaceChildren(tree.element);
    tree.show(root);
    expect(tree.element.getAttribute('role')).toBe('tree');
    expect(tree.element.getAttribute('aria-label')).toBe('Description of the curve');
    const items = [...tree.element.querySelectorAll('[role="treeitem"]')];
    expect(items.map((li) => li.getAttribute('aria-level'))).toEqual(['1', '2', '3', '3', '2', '3']);
    expect(items.map((li) => li.getAttribute('aria-expanded'))).toEqual(['true', 'false', null, null, 'false', null]);
    expect(items.filter((li) => li.getAttribute('tabindex') === '0')).toHaveLength(1);
    expect(items[4]!.getAttribute('aria-posinset')).toBe('2');
    expect(items[4]!.getAttribute('aria-setsize')).toBe('2');
    // An open item's text is its own sentence, not its children's too (what axe's label-content-name-mismatch asks).
    expect(items[0]!.textContent).toBe('Summary');
    expect(items.map((li) => (li as HTMLElement).hidden)).toEqual([false, false, true, true, false, true]);
  });

  it('is walked with the arrow keys: down, in, out, Home and End', () => {
    const tree = createTreeView(document, 'Description');
    document.body.replaceChildren(tree.element);
    tree.show(root);
    (tree.element.querySelector('[role="treeitem"]') as HTMLElement).focus();
    expect(focusedName()).toBe('Summary');
    press('ArrowDown');
    expect(focusedName()).toBe('Arc 1');
    // Arc 1's points are hidden until it is opened: ↓ skips them.
    press('ArrowDown');
    expect(focusedName()).toBe('Arc 2');
    press('ArrowUp');
    press('ArrowRight');
    expect(document.activeElement!.getAttribute('aria-expanded')).toBe('true');
    press('ArrowRight');
    expect(focusedName()).toBe('Point 1a');
    press('ArrowDown');
    expect(focusedName()).toBe('Point 1b');
    press('ArrowLeft');
    expect(focusedName()).toBe('Arc 1');
    press('ArrowLeft');
    expect(document.activeElement!.getAttribute('aria-expanded')).toBe('false');
    press('End');
    expect(focusedName()).toBe('Arc 2');
    press('Home');
    expect(focusedName()).toBe('Summary');
  });

  it('keeps the focused item when it is drawn again from a new frame', () => {
    const tree = createTreeView(document, 'Description');
    document.body.replaceChildren(tree.element);
    tree.show(root);
    (tree.element.querySelector('[role="treeitem"]') as HTMLElement).focus();
    press('ArrowDown');
    press('ArrowDown');
    tree.show({ ...root, label: 'New summary' });
    expect(focusedName()).toBe('Arc 2');
  });
});
