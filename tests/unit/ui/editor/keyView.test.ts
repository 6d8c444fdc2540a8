import { describe, expect, it } from 'vitest';
import { keyViewTransform } from '../../../../src/ui/editor/keyView';
import { toData } from '../../../../src/ui/editor/viewTransform';

const key = (k: string, mods: Partial<{ shiftKey: boolean; ctrlKey: boolean; metaKey: boolean; altKey: boolean }> = {}) => ({
  key: k, shiftKey: false, ctrlKey: false, metaKey: false, altKey: false, ...mods,
});

describe('keyboard pan and zoom', () => {
  const view = { k: 100, x: 50, y: 300 };
  const size = [400, 200] as const;

  it('+ and − zoom by 1.25 about the drawing’s centre, which stays on the same data point', () => {
    const centre = toData(view, [200, 100]);
    const zoomed = keyViewTransform(view, key('+'), size)!;
    expect(zoomed.k).toBe(125);
    expect(toData(zoomed, [200, 100])[0]).toBeCloseTo(centre[0], 12);
    expect(toData(zoomed, [200, 100])[1]).toBeCloseTo(centre[1], 12);
    expect(keyViewTransform(view, key('-'), size)!.k).toBe(80);
    expect(keyViewTransform(view, key('='), size)!.k).toBe(125);
  });

  it('Ctrl or ⌘ with an arrow pans a tenth of the drawing (Shift: half); a bare arrow is the points’', () => {
    expect(keyViewTransform(view, key('ArrowLeft', { ctrlKey: true }), size)).toEqual({ k: 100, x: 90, y: 300 });
    expect(keyViewTransform(view, key('ArrowDown', { metaKey: true }), size)).toEqual({ k: 100, x: 50, y: 280 });
    expect(keyViewTransform(view, key('ArrowRight', { ctrlKey: true, shiftKey: true }), size)).toEqual({ k: 100, x: -150, y: 300 });
    expect(keyViewTransform(view, key('ArrowLeft'), size)).toBeNull();
    expect(keyViewTransform(view, key('+', { altKey: true }), size)).toBeNull();
  });
});
