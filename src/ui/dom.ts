/** The one vocabulary for building DOM in the views: labelled controls, buttons and blocks. */

let counter = 0;

/** A document-unique id for a control, so that labels and descriptions can point at it. */
export function uniqueId(stem: string): string {
  counter += 1;
  return `ripplet-${stem}-${counter}`;
}

/** A heading that names a group of controls. */
export function groupHeading(parent: HTMLElement, text: string): HTMLElement {
  const heading = parent.ownerDocument.createElement('h2');
  heading.className = 'control-heading';
  heading.textContent = text;
  parent.append(heading);
  return heading;
}

/** A <select> labelled `label`, with the given options (value and visible text). */
export function labelledSelect(
  parent: HTMLElement,
  label: string,
  options: readonly { readonly value: string; readonly label: string }[],
): HTMLSelectElement {
  const doc = parent.ownerDocument;
  const field = doc.createElement('div');
  field.className = 'field';
  const select = doc.createElement('select');
  select.id = uniqueId(label.toLowerCase().replace(/\W+/g, '-'));
  const labelElement = labelFor(select, label);
  for (const option of options) {
    const node = doc.createElement('option');
    node.value = option.value;
    node.textContent = option.label;
    select.append(node);
  }
  field.append(labelElement, select);
  parent.append(field);
  return select;
}

/** A <label for> `control` holding exactly `text`: the control's accessible name. */
export function labelFor(control: HTMLElement, text: string): HTMLLabelElement {
  const label = control.ownerDocument.createElement('label');
  label.htmlFor = control.id;
  label.textContent = text;
  return label;
}

/** A checkbox with its label after it. */
export function labelledCheckbox(parent: HTMLElement, label: string): HTMLInputElement {
  const doc = parent.ownerDocument;
  const field = doc.createElement('div');
  field.className = 'check';
  const input = doc.createElement('input');
  input.type = 'checkbox';
  input.id = uniqueId(label.toLowerCase().replace(/\W+/g, '-'));
  const labelElement = labelFor(input, label);
  field.append(input, labelElement);
  parent.append(field);
  return input;
}

/** Writes a form value only when it differs, so that an unchanged control keeps its caret and selection. */
export function setValue(control: HTMLInputElement | HTMLSelectElement, value: string): void {
  if (control.value !== value) control.value = value;
}

/** A plain button with visible text (its accessible name) and an optional class. */
export function textButton(parent: HTMLElement, text: string, className: string | undefined, onClick: (event: MouseEvent) => void): HTMLButtonElement {
  const button = appendElement('button', parent, className, text);
  button.type = 'button';
  button.addEventListener('click', onClick);
  return button;
}

/** A <div> with a class, appended to parent. */
export function block(parent: HTMLElement, className: string, tag: 'div' | 'p' | 'section' | 'ul' = 'div'): HTMLElement {
  const node = parent.ownerDocument.createElement(tag);
  node.className = className;
  parent.append(node);
  return node;
}

/** A new `tag` element, with an optional class and text, appended to `into`. */
export function appendElement<K extends keyof HTMLElementTagNameMap>(tag: K, into: HTMLElement, className?: string, text?: string): HTMLElementTagNameMap[K] {
  const node = into.ownerDocument.createElement(tag);
  if (className !== undefined) node.className = className;
  if (text !== undefined) node.textContent = text;
  into.append(node);
  return node;
}

/** The focused element in node's own tree: inside a shadow root (a <ripplet-editor>), the document sees only the host. */
export function activeElementIn(node: Node): Element | null {
  const root = node.getRootNode();
  // A document or a shadow root (the only roots with an active element), whichever window made it.
  return 'activeElement' in root ? (root as unknown as DocumentOrShadowRoot).activeElement : null;
}
