import { describe, expect, it } from 'vitest';
import { lineKeyStep } from '../../../../src/ui/teach/lineKeys';

const key = (k: string, mods: Partial<{ shiftKey: boolean; ctrlKey: boolean; metaKey: boolean; altKey: boolean }> = {}) => ({
  key: k, shiftKey: false, ctrlKey: false, metaKey: false, altKey: false, ...mods,
});

describe('the Line tool’s ends from the keyboard', () => {
  it('an arrow moves an end 4 screen pixels (Shift 40), in data units at the zoom', () => {
    expect(lineKeyStep(key('ArrowRight'), 200)).toEqual([0.02, 0]);
    expect(lineKeyStep(key('ArrowUp', { shiftKey: true }), 200)).toEqual([0, 0.2]);
    expect(lineKeyStep(key('ArrowLeft', { ctrlKey: true }), 200)).toBeNull();
    expect(lineKeyStep(key('x'), 200)).toBeNull();
  });
});
