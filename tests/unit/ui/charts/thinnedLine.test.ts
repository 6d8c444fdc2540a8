import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { thinnedLinePath } from '../../../../src/ui/charts/thinnedLine';

const identity = (v: number) => v;
const screen = { x: identity, y: identity };

/** The vertices of an M/L path. */
function vertices(d: string): [number, number][] {
  const numbers = (d.match(/-?\d+\.\d+/g) ?? []).map(Number);
  const points: [number, number][] = [];
  for (let i = 0; i + 1 < numbers.length; i += 2) points.push([numbers[i]!, numbers[i + 1]!]);
  return points;
}

describe('thinnedLinePath(samples, { x, y }, column)', () => {
  it('keeps every sample when each lies in its own column', () => {
    expect(thinnedLinePath({ x: [0, 1, 2], y: [5, 6, 4] }, screen, 1)).toBe('M0.00,5.00L1.00,6.00L2.00,4.00');
  });

  it('places each vertex at (x(x_i), y(y_i)) of the scales', () => {
    expect(thinnedLinePath({ x: [0, 1], y: [5, 6] }, { x: (v) => 2 * v, y: (v) => -v }, 1)).toBe('M0.00,-5.00L2.00,-6.00');
  });

  it('keeps the first, lowest, highest and last sample of a column, in sample order', () => {
    // One column [0, 10): first (0, 3), highest (1, 9), lowest (2, −4), last (3, 1).
    const d = thinnedLinePath({ x: [0, 1, 2, 3, 3.5], y: [3, 9, -4, 0, 1] }, screen, 10);
    expect(vertices(d)).toEqual([[0, 3], [1, 9], [2, -4], [3.5, 1]]);
  });

  it('throws a RangeError for a column width that is not positive', () => {
    expect(() => thinnedLinePath({ x: [0], y: [0] }, screen, 0)).toThrow(RangeError);
  });

  it('draws at most four vertices per column, each a sample, and keeps every column’s extremes', () => {
    fc.assert(
      fc.property(fc.array(fc.double({ min: -50, max: 50, noNaN: true }), { minLength: 1, maxLength: 300 }), fc.integer({ min: 1, max: 40 }), (ys, columns) => {
        // Two-decimal abscissae, so that the path's rounding keeps each vertex in its column.
        const xs = ys.map((_, i) => Math.round((i * columns * 100) / ys.length) / 100);
        const drawn = vertices(thinnedLinePath({ x: xs, y: ys }, screen, 1));
        expect(drawn.length).toBeLessThanOrEqual(4 * columns);
        for (let c = 0; c < columns; c++) {
          const inColumn = ys.filter((_, i) => Math.floor(xs[i]!) === c);
          if (inColumn.length === 0) continue;
          const shown = drawn.filter(([x]) => Math.floor(x) === c).map(([, y]) => y);
          expect(Math.min(...shown)).toBeCloseTo(Math.min(...inColumn), 2);
          expect(Math.max(...shown)).toBeCloseTo(Math.max(...inColumn), 2);
        }
      }),
    );
  });
});
