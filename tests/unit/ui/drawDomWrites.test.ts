import { describe, expect, it } from 'vitest';
import { setAttr, setFlag, setText, type AttributeTarget } from '../../../src/ui/draw/domWrites';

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
    let assigned = 0;
    let text = 'a₀ … a₆';
    const node = {
      get textContent() {
        return text;
      },
      set textContent(value: string) {
        assigned++;
        text = value;
      },
    };
    expect(setText(node, 'a₀ … a₆')).toBe(false);
    expect(setText(node, 'a₀ … a₈')).toBe(true);
    expect(assigned).toBe(1);

    let flagWrites = 0;
    let hidden = true;
    const panel = {
      get hidden() {
        return hidden;
      },
      set hidden(value: boolean) {
        flagWrites++;
        hidden = value;
      },
    };
    setFlag(panel, 'hidden', true);
    setFlag(panel, 'hidden', false);
    expect(flagWrites).toBe(1);
    expect(panel.hidden).toBe(false);
  });
});
