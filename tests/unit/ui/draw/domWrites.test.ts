import { describe, expect, it } from 'vitest';
import { setAttr, setFlag, setText, type AttributeTarget } from '../../../../src/ui/draw/domWrites';

/** An element stand-in that counts writes. */
function fakeElement(initial: Record<string, string> = {}) {
  const attributes = new Map(Object.entries(initial));
  const writes: string[] = [];
  const node: AttributeTarget = {
    getAttribute: (name) => attributes.get(name) ?? null,
    setAttribute: (name, value) => {
      writes.push(`set ${name}=${value}`);
      attributes.set(name, value);
    },
    removeAttribute: (name) => {
      writes.push(`remove ${name}`);
      attributes.delete(name);
    },
  };
  return { node, writes, attributes };
}

/** A stand-in with one property `key` that counts how often it is assigned. */
function countingProperty<K extends string, V>(key: K, initial: V): { readonly node: Record<K, V>; readonly assigned: () => number } {
  let value = initial;
  let assigned = 0;
  const node = Object.defineProperty({}, key, {
    get: () => value,
    set: (next: V) => {
      assigned++;
      value = next;
    },
  }) as Record<K, V>;
  return { node, assigned: () => assigned };
}

describe('setAttr', () => {
  it('writes an attribute only when its value differs', () => {
    const { node, writes } = fakeElement({ d: 'M0,0' });
    expect(setAttr(node, 'd', 'M0,0')).toBe(false);
    expect(setAttr(node, 'd', 'M1,1')).toBe(true);
    expect(setAttr(node, 'd', 'M1,1')).toBe(false);
    expect(writes).toEqual(['set d=M1,1']);
  });

  it('removes the attribute for null, once', () => {
    const { node, writes, attributes } = fakeElement({ hidden: '' });
    setAttr(node, 'hidden', null);
    setAttr(node, 'hidden', null);
    expect(attributes.has('hidden')).toBe(false);
    expect(writes).toEqual(['remove hidden']);
  });
});

describe('setText and setFlag', () => {
  it('write only a different text or flag', () => {
    const text = countingProperty('textContent', 'a₀ … a₆');
    const target = Object.assign(text.node, { firstChild: null, lastChild: null });
    expect(setText(target, 'a₀ … a₆')).toBe(false);
    expect(setText(target, 'a₀ … a₈')).toBe(true);
    expect(text.assigned()).toBe(1);

    const flag = countingProperty('hidden', true);
    setFlag(flag.node, 'hidden', true);
    setFlag(flag.node, 'hidden', false);
    expect(flag.assigned()).toBe(1);
    expect(flag.node.hidden).toBe(false);
  });
});

describe('setText on an element', () => {
  it('changes a lone text node in place, and replaces mixed content', () => {
    const label = document.createElement('span');
    label.textContent = '0.25';
    const node = label.firstChild;
    expect(setText(label, '0.3')).toBe(true);
    expect(label.firstChild).toBe(node);
    expect(label.textContent).toBe('0.3');
    expect(setText(label, '0.3')).toBe(false);

    label.append(document.createElement('b'));
    expect(setText(label, 'plain')).toBe(true);
    expect(label.childNodes).toHaveLength(1);
    expect(label.textContent).toBe('plain');
    expect(setText(label, '')).toBe(true);
    expect(label.childNodes).toHaveLength(0);
  });
});
