import { describe, expect, it } from 'vitest';
import { pointKeyAction, type KeyPress } from '../../../../src/ui/editor/keyboard';

const press = (key: string, mods: Partial<KeyPress> = {}): KeyPress =>
  ({ key, shiftKey: false, ctrlKey: false, metaKey: false, altKey: false, ...mods });

describe('pointKeyAction', () => {
  it('arrow keys move the point 0.01 data units, y up', () => {
    expect(pointKeyAction(press('ArrowRight'), 2, [1, 1])).toEqual({ type: 'design/movePoint', index: 2, point: [1.01, 1] });
    expect(pointKeyAction(press('ArrowLeft'), 2, [1, 1])).toEqual({ type: 'design/movePoint', index: 2, point: [0.99, 1] });
    expect(pointKeyAction(press('ArrowUp'), 0, [0, 0])).toEqual({ type: 'design/movePoint', index: 0, point: [0, 0.01] });
    expect(pointKeyAction(press('ArrowDown'), 0, [0, 0])).toEqual({ type: 'design/movePoint', index: 0, point: [0, -0.01] });
  });

  it('Shift with an arrow moves 0.1 data units', () => {
    expect(pointKeyAction(press('ArrowUp', { shiftKey: true }), 1, [0, 0.5])).toEqual({ type: 'design/movePoint', index: 1, point: [0, 0.6] });
  });

  it('Delete and Backspace delete the point', () => {
    expect(pointKeyAction(press('Delete'), 3, [0, 0])).toEqual({ type: 'design/deletePoint', index: 3 });
    expect(pointKeyAction(press('Backspace'), 0, [0, 0])).toEqual({ type: 'design/deletePoint', index: 0 });
  });

  it('other keys, and keys with Ctrl, Cmd or Alt, are left to the page', () => {
    expect(pointKeyAction(press('a'), 0, [0, 0])).toBeNull();
    expect(pointKeyAction(press('constructor'), 0, [0, 0])).toBeNull();
    expect(pointKeyAction(press('ArrowLeft', { ctrlKey: true }), 0, [0, 0])).toBeNull();
    expect(pointKeyAction(press('z', { metaKey: true }), 0, [0, 0])).toBeNull();
    expect(pointKeyAction(press('Delete', { altKey: true }), 0, [0, 0])).toBeNull();
  });
});
