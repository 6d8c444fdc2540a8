import { appendElement, labelFor, labelledCheckbox, uniqueId } from '../dom';

/** An <input> of the given type with a real <label for> holding exactly `label` (its accessible name). */
export function labelledInput(parent: HTMLElement, label: string, type: 'text' | 'number'): HTMLInputElement {
  const doc = parent.ownerDocument;
  const wrapper = doc.createElement('div');
  wrapper.className = 'field';
  const input = doc.createElement('input');
  input.type = type;
  if (type === 'number') input.step = 'any';
  input.id = uniqueId(label.replace(/\W+/g, '-') || 'field');
  const labelElement = labelFor(input, label);
  wrapper.append(labelElement, input);
  parent.append(wrapper);
  return input;
}

/** A named panel section that a checkbox opens: the section, its checkbox, and the body the checkbox shows. */
export function toggledSection(
  container: HTMLElement, className: string, name: string, checkboxLabel: string,
): { readonly section: HTMLElement; readonly toggle: HTMLInputElement; readonly body: HTMLDivElement } {
  const doc = container.ownerDocument;
  const section = doc.createElement('section');
  section.className = className;
  section.setAttribute('aria-label', name);
  container.append(section);
  const toggle = labelledCheckbox(section, checkboxLabel);
  const body = doc.createElement('div');
  body.className = 'analysis-body';
  section.append(body);
  return { section, toggle, body };
}

/** The panel's message line, read out as it changes: what is wrong with a field, or with the job. */
export function messageLine(parent: HTMLElement, stem: string): HTMLParagraphElement {
  const message = appendElement('p', parent, 'analysis-message');
  message.id = uniqueId(stem);
  message.setAttribute('aria-live', 'polite');
  return message;
}
