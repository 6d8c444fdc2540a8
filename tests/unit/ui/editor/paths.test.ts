import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { polygonPath, polylinePath, polylinesPath } from '../../../../src/ui/editor/paths';
import type { Point } from '../../../../src/state/types';

/** Reads path data back into commands and numbers, independently of how it was written. */
function parse(d: string): { commands: string; numbers: number[] } {
  return {
    commands: d.replace(/[^MLZ]/g, ''),
    numbers: (d.match(/-?\d+\.\d+/g) ?? []).map(Number),
  };
}

describe('polylinePath', () => {
  it('writes each coordinate with six decimals, M then L', () => {
    expect(polylinePath(new Float64Array([0, 0, 1, 2.5, -1.25, 1 / 3]), false)).toBe(
      'M0.000000,0.000000L1.000000,2.500000L-1.250000,0.333333',
    );
  });

  it('closes a closed polyline with Z', () => {
    expect(polylinePath([0, 0, 1, 0, 1, 1], true)).toBe('M0.000000,0.000000L1.000000,0.000000L1.000000,1.000000Z');
  });

  it('is empty for no points, and a lone point is not closed', () => {
    expect(polylinePath(new Float64Array(0), true)).toBe('');
    expect(polylinePath([2, 3], true)).toBe('M2.000000,3.000000');
  });

  it('round-trips every coordinate to within half a millionth', () => {
    const coordinate = fc.double({ min: -1e6, max: 1e6, noNaN: true });
    fc.assert(
      fc.property(fc.array(fc.tuple(coordinate, coordinate), { maxLength: 30 }), fc.boolean(), (points, closed) => {
        const flat = points.flat();
        const { commands, numbers } = parse(polylinePath(flat, closed));
        const expected = points.length === 0 ? '' : 'M' + 'L'.repeat(points.length - 1) + (closed && points.length > 1 ? 'Z' : '');
        expect(commands).toBe(expected);
        expect(numbers).toHaveLength(flat.length);
        numbers.forEach((value, i) => expect(Math.abs(value - (flat[i] as number))).toBeLessThanOrEqual(5e-7 + 1e-12 * Math.abs(value)));
      }),
    );
  });
});

describe('polygonPath', () => {
  it('draws the control points as polylinePath draws the same coordinates flattened', () => {
    const coordinate = fc.double({ min: -100, max: 100, noNaN: true });
    fc.assert(
      fc.property(fc.array(fc.tuple(coordinate, coordinate), { maxLength: 20 }), fc.boolean(), (points, closed) => {
        expect(polygonPath(points as Point[], closed)).toBe(polylinePath(points.flat(), closed));
      }),
    );
  });
});

describe('polylinesPath', () => {
  it('puts each polyline in one string as its own subpath', () => {
    const d = polylinesPath([new Float64Array([0, 0, 1, 1]), new Float64Array([2, 2, 3, 3, 4, 4])], true);
    expect(d).toBe('M0.000000,0.000000L1.000000,1.000000ZM2.000000,2.000000L3.000000,3.000000L4.000000,4.000000Z');
    expect(polylinesPath([], false)).toBe('');
  });
});
