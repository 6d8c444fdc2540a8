import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { gridLabel, gridLines, gridStep, MIN_GRID_PIXELS, multiplesIn, snapToGrid } from '../../../../src/ui/designer/grid';

const zoom = fc.double({ min: 1e-6, max: 1e9, noNaN: true });
const coordinate = fc.double({ min: -1e6, max: 1e6, noNaN: true, noDefaultInfinity: true });
const isNice = (step: number): boolean => {
  const e = Math.floor(Math.log10(step) + 1e-12);
  const mantissa = step / 10 ** e;
  return [1, 2, 5].some((m) => Math.abs(mantissa - m) < 1e-9);
};

describe('gridStep(k)', () => {
  it('is 1, 2 or 5 × 10^e, at least MIN_GRID_PIXELS apart on screen, and the smallest such', () => {
    fc.assert(
      fc.property(zoom, (k) => {
        const step = gridStep(k);
        expect(isNice(step)).toBe(true);
        expect(step).toBeGreaterThanOrEqual(1e-4 * (1 - 1e-12));
        if (step > 1e-4 * 1.0001) {
          expect(step * k).toBeGreaterThanOrEqual(MIN_GRID_PIXELS * (1 - 1e-9));
          // The next finer nice step (÷2, ÷2.5 or ÷2) would be too close.
          const finer = isNice(step / 2) ? step / 2 : step / 2.5;
          expect(finer * k).toBeLessThan(MIN_GRID_PIXELS);
        }
      }),
    );
  });

  it('follows the zoom: 400 px per unit gives 0.1, 100 gives 0.5, 10 gives 5', () => {
    expect(gridStep(400)).toBeCloseTo(0.1, 15);
    expect(gridStep(100)).toBe(0.5);
    expect(gridStep(10)).toBe(5);
    expect(gridStep(1e9)).toBeCloseTo(1e-4, 18);
  });
});

describe('snapToGrid(p, step)', () => {
  it('moves each coordinate to the nearest multiple of step, by at most step / 2, and is idempotent', () => {
    fc.assert(
      fc.property(coordinate, coordinate, zoom, (x, y, k) => {
        const step = gridStep(k);
        const snapped = snapToGrid([x, y], step);
        for (const [before, after] of [[x, snapped[0]], [y, snapped[1]]] as const) {
          const n = after / step;
          expect(Math.abs(n - Math.round(n))).toBeLessThan(1e-6);
          expect(Math.abs(after - before)).toBeLessThanOrEqual(step / 2 + Math.abs(before) * 1e-12);
        }
        expect(snapToGrid(snapped, step)).toEqual(snapped);
      }),
    );
  });
});

describe('grid lines', () => {
  it('lists every multiple of step inside the interval, in order', () => {
    expect(multiplesIn(-0.25, 0.45, 0.2).map((v) => Number(v.toFixed(10)))).toEqual([-0.2, 0, 0.2, 0.4]);
    expect(multiplesIn(0.01, 0.09, 0.1)).toEqual([]);
  });

  it('cover the view: x from the left edge to the right, y from the bottom to the top', () => {
    // 100 px per unit, origin at (50, 150): the view 0…300 × 0…200 px shows x ∈ [−0.5, 2.5], y ∈ [−0.5, 1.5].
    const { xs, ys } = gridLines({ k: 100, x: 50, y: 150 }, 300, 200, 0.5);
    expect(xs).toEqual([-0.5, 0, 0.5, 1, 1.5, 2, 2.5]);
    expect(ys).toEqual([-0.5, 0, 0.5, 1, 1.5]);
  });

  it('label with the decimals the spacing needs, and zero as "0"', () => {
    expect(gridLabel(0.30000000000000004, 0.1)).toBe('0.3');
    expect(gridLabel(-0.0000001, 0.1)).toBe('0');
    expect(gridLabel(-0.2, 0.1)).toBe('-0.2');
    expect(gridLabel(-1e-17, 1)).toBe('0');
    expect(gridLabel(0.05, 0.05)).toBe('0.05');
    expect(gridLabel(20, 10)).toBe('20');
  });
});
