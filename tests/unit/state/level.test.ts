import { describe, expect, it } from 'vitest';
import { makeMask } from '../../../src/schemes/index';
import { defaultDesign } from '../../../src/state/defaults';
import { phiLevel, resolveLevel, sampleLevel } from '../../../src/state/level';
import type { Design } from '../../../src/state/types';

const square: Design = { ...defaultDesign, scheme: { family: 'bspline', N: 3, M: 2 }, points: [[0, 0], [1, 0], [1, 1], [0, 1]] };
const cubic = makeMask(square.scheme);
const pitolli = makeMask(defaultDesign.scheme);

describe('resolveLevel', () => {
  it("'auto' refines until a span's segments are at most 2 px: 100 px spans, M = 2 → J = 6", () => {
    // Perimeter 4 at 100 px per unit over 4 spans: 100 px per span; 100/2^5 > 2 ≥ 100/2^6.
    expect(resolveLevel(square, 100, cubic)).toEqual({ level: 6, capped: false });
    expect(resolveLevel(square, 1, cubic)).toEqual({ level: 0, capped: false });
  });

  it("'auto' on Π_c with M = 3 gives the smallest J with (length·ppu/5)/3^J ≤ 2", () => {
    const length = 1 + Math.hypot(0.5, 2 / 3) + Math.hypot(0.5, 1 / 3) + 1 + 1;
    const perSpan = (length * 400) / 5;
    const J = Math.ceil(Math.log(perSpan / 2) / Math.log(3));
    expect(perSpan / 3 ** J).toBeLessThanOrEqual(2);
    expect(perSpan / 3 ** (J - 1)).toBeGreaterThan(2);
    expect(resolveLevel(defaultDesign, 400, pitolli).level).toBe(J);
  });

  it('counts the open spans n − L + 1, so an open curve needs a higher level', () => {
    const openSquare: Design = { ...square, closed: false };
    // Open polygon length 3 at 100 px over 4 − 4 + 1 = 1 span: 300/2^8 ≤ 2 < 300/2^7.
    expect(resolveLevel(openSquare, 100, cubic).level).toBe(8);
  });

  it('keeps an explicit level that fits, and lowers one that would exceed 2^18 points with a note', () => {
    expect(resolveLevel({ ...defaultDesign, level: 5 }, 100, pitolli)).toEqual({ level: 5, capped: false });
    // 5·3^9 = 98415 ≤ 2^18 < 5·3^10; level 12 would be 5·3^12 = 2657205 points.
    expect(resolveLevel({ ...defaultDesign, level: 12 }, 100, pitolli)).toEqual({ level: 9, capped: true, note: 'level 12 would draw 2.7·10^6 points; drawing level 9' });
  });

  it("never lets 'auto' exceed the cap either", () => {
    const result = resolveLevel(defaultDesign, 1e12, pitolli);
    expect(result.level).toBe(9);
    expect(result.capped).toBe(true);
  });

  it('refuses a non-positive scale', () => {
    expect(() => resolveLevel(defaultDesign, 0, pitolli)).toThrow(RangeError);
    expect(() => resolveLevel(defaultDesign, Number.NaN, pitolli)).toThrow(/pixelsPerUnit must be a positive finite number/);
  });
});

describe('phiLevel', () => {
  it('takes the smallest J with L·M^J ≥ 1024 samples', () => {
    // Pitolli N = 2, M = 3: L = 3, and 3·3^5 = 729 < 1024 ≤ 3·3^6.
    expect(phiLevel(pitolli)).toBe(6);
    // Cubic B-spline: L = 4, 4·2^8 = 1024.
    expect(phiLevel(cubic)).toBe(8);
  });
});

describe('sampleLevel', () => {
  it('is the lowest level whose closed curve has at least the points asked for: 4·2^J ≥ 512 → J = 7', () => {
    expect(sampleLevel(square, cubic, 512)).toBe(7);
    expect(sampleLevel(square, cubic, 4)).toBe(0);
    expect(sampleLevel(square, cubic, 5)).toBe(1);
  });

  it('stops at the overlay cap (10) however many points are asked for', () => {
    expect(sampleLevel(square, cubic, 2 ** 30)).toBe(10);
  });
});
