/** A plain button with visible text (its accessible name) and a class. */
export function textButton(parent: HTMLElement, text: string, className: string, onClick: (event: MouseEvent) => void): HTMLButtonElement {
  const button = parent.ownerDocument.createElement('button');
  button.type = 'button';
  button.className = className;
  button.textContent = text;
  button.addEventListener('click', onClick);
  parent.append(button);
  return button;
}

/** A <div> with a class, appended to parent. */
export function block(parent: HTMLElement, className: string, tag: 'div' | 'p' | 'section' | 'ul' = 'div'): HTMLElement {
  const node = parent.ownerDocument.createElement(tag);
  node.className = className;
  parent.append(node);
  return node;
}
