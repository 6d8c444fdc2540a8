import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { resizedTransform } from '../../../../src/ui/editor/resizeView';
import { toData, toScreen, type ViewTransform } from '../../../../src/ui/editor/viewTransform';

const size = fc.tuple(fc.double({ min: 50, max: 4000, noNaN: true }), fc.double({ min: 50, max: 4000, noNaN: true }));
const view = fc.record({
  k: fc.double({ min: 1e-3, max: 1e4, noNaN: true }),
  x: fc.double({ min: -1e4, max: 1e4, noNaN: true }),
  y: fc.double({ min: -1e4, max: 1e4, noNaN: true }),
});

describe('resizedTransform(t, before, after)', () => {
  it('keeps the data point at the centre of the view at the centre', () => {
    fc.assert(
      fc.property(view, size, size, (t: ViewTransform, before, after) => {
        const centre = toData(t, [before[0] / 2, before[1] / 2]);
        const [sx, sy] = toScreen(resizedTransform(t, before, after), centre);
        expect(sx).toBeCloseTo(after[0] / 2, 6);
        expect(sy).toBeCloseTo(after[1] / 2, 6);
      }),
    );
  });

  it('scales by the smaller ratio of the sides, so that what was in view stays in view', () => {
    const t = { k: 100, x: 10, y: 300 };
    expect(resizedTransform(t, [400, 300], [800, 450]).k).toBe(150);
    expect(resizedTransform(t, [400, 300], [200, 300]).k).toBe(50);
  });

  it('returns the same view for the same size, and for an empty size before or after', () => {
    const t = { k: 3, x: 1, y: 2 };
    expect(resizedTransform(t, [640, 480], [640, 480])).toEqual(t);
    expect(resizedTransform(t, [0, 0], [640, 480])).toBe(t);
    expect(resizedTransform(t, [640, 480], [0, 480])).toBe(t);
  });
});
