import { afterEach, describe, expect, it } from 'vitest';
import { createParamSliders } from '../../../../src/ui/controls/paramSliders';
import { key, mount, pointer, typeInto, unmount } from '../mount';

const hOf = (state: { design: { scheme: object } }): number | undefined => (state.design.scheme as { h?: number }).h;

function rowOf(root: HTMLElement, name: string): { slider: HTMLInputElement; box: HTMLInputElement } {
  const row = root.querySelector<HTMLElement>(`div.param[data-param="${name}"]`);
  if (row === null) throw new Error(`no row for ${name}`);
  return { slider: row.querySelector('input[type=range]')!, box: row.querySelector('input[type=number]')! };
}

function slide(slider: HTMLInputElement, value: string): void {
  slider.value = value;
  slider.dispatchEvent(new (slider.ownerDocument.defaultView!).Event('input', { bubbles: true }));
}

afterEach(unmount);

describe('the parameter sliders', () => {
  it('show the scheme’s h, each labelled by its name and described by its note', () => {
    const { root, store } = mount(createParamSliders);
    const { slider, box } = rowOf(root, 'h');
    expect(Number(slider.value)).toBe(hOf(store.getState()));
    expect(Number(box.value)).toBe(hOf(store.getState()));
    expect(root.querySelector(`label[for="${slider.id}"]`)?.textContent).toBe('h');
    const note = root.querySelector(`#${slider.getAttribute('aria-describedby')}`);
    expect(note?.textContent?.length).toBeGreaterThan(0);
  });

  it('make a pointer drag through several values one undo step', () => {
    const { root, store } = mount(createParamSliders);
    const { slider } = rowOf(root, 'h');
    const before = store.getState().history.past.length;
    pointer(slider, 'pointerdown');
    for (const v of ['0.2', '0.3', '0.45']) slide(slider, v);
    expect(hOf(store.getState())).toBe(0.45);
    expect(store.getState().history.past.length).toBe(before);
    pointer(slider, 'pointerup');
    expect(store.getState().history.past.length).toBe(before + 1);
  });

  it('put h back when Escape ends a keyboard gesture', () => {
    const { root, store } = mount(createParamSliders);
    const { slider } = rowOf(root, 'h');
    const start = hOf(store.getState());
    key(slider, 'ArrowRight');
    slide(slider, '0.9');
    expect(hOf(store.getState())).toBe(0.9);
    key(slider, 'Escape');
    expect(hOf(store.getState())).toBe(start);
    expect(Number(slider.value)).toBe(start);
  });

  it('refuse a typed value outside the range, say why beside the box, and keep the design', () => {
    const { root, store } = mount(createParamSliders);
    const { box } = rowOf(root, 'h');
    const design = store.getState().design;
    typeInto(box, '7');
    expect(store.getState().design).toBe(design);
    expect(box.getAttribute('aria-invalid')).toBe('true');
    const error = box.parentElement!.querySelector<HTMLElement>('.param-error')!;
    expect(error.hidden).toBe(false);
    expect(error.textContent).toMatch(/h/);
    expect(store.getState().notices.some((n) => n.text === error.textContent)).toBe(true);
  });

  it('accept a typed value in range as one undo step and clear the complaint', () => {
    const { root, store } = mount(createParamSliders);
    const { box, slider } = rowOf(root, 'h');
    typeInto(box, '7');
    const before = store.getState().history.past.length;
    typeInto(box, '0.75');
    expect(hOf(store.getState())).toBe(0.75);
    expect(store.getState().history.past.length).toBe(before + 1);
    expect(box.getAttribute('aria-invalid')).toBe('false');
    expect(Number(slider.value)).toBe(0.75);
  });

  // What a person can type into N's box (a browser's number box reads text as empty), each with its message.
  it.each([
    ['nothing', '', 'N must be a whole number from 2 to 12; the box is empty'],
    ['an out-of-range number', '99', 'N must be a whole number from 2 to 12; 99 is too large'],
    ['a fraction', '2.5', 'N must be a whole number from 2 to 12; 2.5 is not whole'],
  ])('refuse N given %s with its message, beside the box and in a notice, and change nothing', (_what, text, message) => {
    const { root, store } = mount(createParamSliders);
    const { box } = rowOf(root, 'N');
    const design = store.getState().design;
    typeInto(box, text);
    expect(root.querySelector('.param[data-param="N"] .param-error')?.textContent).toBe(message);
    expect(store.getState().notices.map((n) => n.text)).toContain(message);
    expect(store.getState().design).toBe(design);
    expect(store.getState().history.past.length).toBe(0);
  });
});
