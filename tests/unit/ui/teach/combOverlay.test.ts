import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { combLength, typicalCurvature } from '../../../../src/ui/teach/combOverlay';

describe('combLength', () => {
  it('typicalCurvature is the median |κ|, so one sharp corner does not move it', () => {
    expect(typicalCurvature(Float64Array.from([1, -2, 3, 1e9, 2]))).toBe(2);
    expect(typicalCurvature(Float64Array.from([0, NaN, Infinity]))).toBe(0);
  });

  it('at scale ×1 no tooth is longer than 7 % of the curve, whatever its curvature, so the comb stays beside it', () => {
    fc.assert(
      fc.property(
        fc.array(fc.double({ min: -1e6, max: 1e6, noNaN: true }), { minLength: 1, maxLength: 200 }),
        fc.double({ min: 1e-3, max: 1e3, noNaN: true }),
        (values, size) => {
          const kappa = Float64Array.from(values);
          const { scale, max } = combLength(kappa, size, 0);
          expect(max).toBeLessThanOrEqual(0.07 * size + 1e-12);
          // The median tooth is a visible share of the curve, not a hair.
          if (typicalCurvature(kappa) > 0) expect(scale * typicalCurvature(kappa)).toBeGreaterThanOrEqual(0.02 * size);
        },
      ),
    );
  });

  it('each step of the Comb scale doubles the teeth and their cap', () => {
    const kappa = Float64Array.from([1, 2, 3, 50]);
    const one = combLength(kappa, 10, 0);
    const two = combLength(kappa, 10, 1);
    expect(two.scale).toBeCloseTo(2 * one.scale, 12);
    expect(two.max).toBeCloseTo(2 * one.max, 12);
  });

  it('a straight curve (κ = 0 everywhere) has no teeth', () => {
    expect(combLength(new Float64Array(10), 5, 0)).toEqual({ scale: 0, max: 0 });
  });
});
