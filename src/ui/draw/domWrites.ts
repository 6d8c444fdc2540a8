/**
 * Writes to the DOM that happen only when the value differs from what is there. Setting an attribute or
 * textContent to its current value still invalidates style and layout (and an SVG element's geometry), so a
 * view redrawn every frame writes through these.
 */

/** The part of Element the attribute writer uses. */
export type AttributeTarget = Pick<Element, 'getAttribute' | 'setAttribute' | 'removeAttribute'>;

/** The part of Node the text writer uses. */
export type TextTarget = Pick<Node, 'textContent' | 'firstChild' | 'lastChild'>;

const TEXT_NODE = 3;

/** Sets attribute `name` to `value`, or removes it for null, unless it already is so; true when it wrote. */
export function setAttr(node: AttributeTarget, name: string, value: string | null): boolean {
  const current = node.getAttribute(name);
  if (current === value) return false;
  if (value === null) node.removeAttribute(name);
  else node.setAttribute(name, value);
  return true;
}

/** Sets the node's text to `text` unless it already is; true when it wrote. */
export function setText(node: TextTarget, text: string): boolean {
  const only = node.firstChild ?? null;
  // A lone text node takes the new text in place: replacing it would rebuild its layout object each frame.
  if (only !== null && only === node.lastChild && only.nodeType === TEXT_NODE && text !== '') {
    const textNode = only as Text;
    if (textNode.data === text) return false;
    textNode.data = text;
    return true;
  }
  if (node.textContent === text) return false;
  node.textContent = text;
  return true;
}

/** Sets a boolean DOM property (hidden, disabled, checked) unless it already has the value. */
export function setFlag<T extends object, K extends { [P in keyof T]: T[P] extends boolean ? P : never }[keyof T]>(node: T, name: K, value: T[K]): void {
  if (node[name] !== value) node[name] = value;
}
