import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { line } from 'd3-shape';
import { linePath } from '../../../../src/ui/charts/linePath';

describe('linePath', () => {
  it('writes M then L through (x(k), y(v_k)), to three decimals', () => {
    expect(linePath([0.25, 0.5], (k) => 10 * k, (v) => 100 - 100 * v)).toBe('M0,75L10,50');
    expect(linePath([1 / 3, 2 / 3], (k) => k, (v) => v)).toBe('M0,0.333L1,0.667');
  });

  it('is null for no values, and closes a lone point', () => {
    expect(linePath([], (k) => k, (v) => v)).toBeNull();
    expect(linePath([3], (k) => k, (v) => v)).toBe('M0,3Z');
  });

  it("gives what d3-shape's line() gives for the same values and scales", () => {
    const value = fc.double({ noNaN: true, min: -1e6, max: 1e6 });
    fc.assert(
      fc.property(fc.array(value, { maxLength: 12 }), value, value, (values, scale, shift) => {
        const x = (k: number) => scale * k + shift;
        const y = (v: number) => shift - scale * v;
        expect(linePath(values, x, y)).toBe(line<number>().x((_, k) => x(k)).y((v) => y(v))(values));
      }),
    );
  });
});
