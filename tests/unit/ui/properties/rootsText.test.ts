import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { Complex } from '../../../../src/core/types';
import { EXTENTS, MAX_EXTENT, placeRoot, rootsExtent, rootsScales, ROOTS_PAD, ROOTS_SIZE } from '../../../../src/ui/properties/rootsScale';
import { complexText, inLeftHalfPlane, rootsCaption } from '../../../../src/ui/properties/rootsText';

const complex = fc.record({ re: fc.double({ min: -50, max: 50, noNaN: true }), im: fc.double({ min: -50, max: 50, noNaN: true }) });

describe('rootsExtent', () => {
  it('rootsExtent always shows the unit circle with room to spare', () => {
    fc.assert(fc.property(fc.array(complex, { maxLength: 6 }), (roots) => {
      expect(rootsExtent(roots)).toBeGreaterThan(1.2);
    }));
  });

  it('rootsExtent holds every root with a 10% margin when one of the offered extents can, and picks the smallest such', () => {
    fc.assert(
      fc.property(fc.array(complex, { minLength: 1, maxLength: 6 }), (roots) => {
        const reach = Math.max(...roots.map((z) => Math.max(Math.abs(z.re), Math.abs(z.im))));
        const extent = rootsExtent(roots);
        if (1.1 * reach <= MAX_EXTENT) {
          expect(extent).toBeGreaterThanOrEqual(1.1 * reach);
          expect(EXTENTS.filter((e) => e < extent).every((e) => e < 1.1 * reach)).toBe(true);
        } else {
          expect(extent).toBe(MAX_EXTENT);
        }
      }),
    );
  });

  it('rootsExtent of Pitolli M = 3, h = 0.5 (roots −2 ± √3) would need 4.1, so the plot stops at ±4', () => {
    expect(rootsExtent([{ re: -2 - Math.sqrt(3), im: 0 }, { re: -2 + Math.sqrt(3), im: 0 }])).toBe(4);
    expect(rootsExtent([{ re: 0, im: 1 }, { re: 0, im: -1 }])).toBe(1.25);
    expect(rootsExtent([])).toBe(1.25);
  });
});

describe('rootsScales', () => {
  it('rootsScales puts 0 at the centre, ±R at the padded edges, with equal units and the imaginary axis upwards', () => {
    const { x, y } = rootsScales(2);
    expect(x(0)).toBe(ROOTS_SIZE / 2);
    expect(y(0)).toBe(ROOTS_SIZE / 2);
    expect(x(-2)).toBe(ROOTS_PAD);
    expect(x(2)).toBe(ROOTS_SIZE - ROOTS_PAD);
    expect(y(2)).toBe(ROOTS_PAD);
    expect(x(1) - x(0)).toBeCloseTo(y(0) - y(1), 12);
    expect(x(1) - x(0)).toBeCloseTo((ROOTS_SIZE - 2 * ROOTS_PAD) / 4, 12);
  });
});

describe('placeRoot', () => {
  it('placeRoot keeps a root inside the frame as it is', () => {
    expect(placeRoot({ re: -0.5, im: 0.75 }, 1.25)).toEqual({ re: -0.5, im: 0.75, clamped: false });
  });

  it('placeRoot moves a root beyond the frame onto its own ray, inside the frame, and marks it', () => {
    fc.assert(
      fc.property(complex, fc.constantFrom(...EXTENTS), (z, extent) => {
        fc.pre(Math.max(Math.abs(z.re), Math.abs(z.im)) > extent);
        const p = placeRoot(z, extent);
        expect(p.clamped).toBe(true);
        expect(Math.max(Math.abs(p.re), Math.abs(p.im))).toBeLessThanOrEqual(extent);
        expect(Math.max(Math.abs(p.re), Math.abs(p.im))).toBeGreaterThan(0.9 * extent);
        // Same ray: the cross product vanishes and the dot product is positive.
        expect(Math.abs(p.re * z.im - p.im * z.re)).toBeLessThanOrEqual(1e-9 * Math.hypot(z.re, z.im) ** 2);
        expect(p.re * z.re + p.im * z.im).toBeGreaterThan(0);
      }),
    );
  });
});

describe('root text', () => {
  it('complexText writes a root as a + bi to four digits, with true minus signs', () => {
    expect(complexText({ re: -2 + Math.sqrt(3), im: 0 })).toBe('−0.2679');
    expect(complexText({ re: -0.5, im: Math.sqrt(3) / 2 })).toBe('−0.5 + 0.866i');
    expect(complexText({ re: 0.25, im: -1 })).toBe('0.25 − i');
    expect(complexText({ re: 1e-17, im: -1 })).toBe('−i');
    expect(complexText({ re: 0, im: 0 })).toBe('0');
  });

  it('inLeftHalfPlane is false on the imaginary axis, so ±i do not make q Hurwitz', () => {
    expect(inLeftHalfPlane({ re: -0.1, im: 3 })).toBe(true);
    expect(inLeftHalfPlane({ re: 1e-17, im: 1 })).toBe(false);
    expect(inLeftHalfPlane({ re: -1e-17, im: 1 })).toBe(false);
  });

  it('rootsCaption says whether all roots have Re z < 0, and counts roots gone to ∞', () => {
    const hurwitz: Complex[] = [{ re: -3.732, im: 0 }, { re: -0.268, im: 0 }];
    expect(rootsCaption(hurwitz, 3)).toBe('2 roots: all have Re z < 0, so q is Hurwitz.');
    // Pitolli M = 3, h = 1.5: q ∝ 1 + z², roots ±i on the imaginary axis.
    expect(rootsCaption([{ re: 0, im: 1 }, { re: 0, im: -1 }], 3)).toBe('2 roots: 2 with Re z ≥ 0, so q is not Hurwitz.');
    expect(rootsCaption([], 1)).toBe('q is a constant: no finite roots.');
    // Pitolli h = 0: q = z/3 with a vanishing top coefficient.
    expect(rootsCaption([{ re: 0, im: 0 }], 3)).toBe(
      "1 root: 1 with Re z ≥ 0, so q is not Hurwitz. 1 more root at ∞ (q's top coefficient vanishes).",
    );
  });
});
