import { describe, expect, it } from 'vitest';
import { maskText, phiText } from '../../../../src/ui/charts/chartText';

const grid = (n: number, step: number): number[] => Array.from({ length: n }, (_, i) => i * step);

describe('phiText', () => {
  it("names the quadratic B-spline's support [0, 3] and its maximum 3/4 at x = 1.5", () => {
    // B₂(x) = x²/2, (−2x² + 6x − 3)/2, (3 − x)²/2 on [0, 1], [1, 2], [2, 3], sampled at the halves.
    const x = grid(7, 0.5);
    const y = x.map((t) => (t <= 1 ? t * t / 2 : t <= 2 ? (-2 * t * t + 6 * t - 3) / 2 : (3 - t) ** 2 / 2));
    expect(phiText(x, y, [0, 3])).toBe('φ has support [0, 3] and maximum 0.75 at x = 1.5.');
  });

  it('gives a plateau as an interval: the box on [1, 2] of h = 0, N = 2, M = 2', () => {
    const x = grid(7, 0.5);
    const y = x.map((t) => (t >= 1 && t <= 2 ? 1 : 0));
    expect(phiText(x, y, [0, 3])).toBe('φ has support [0, 3] and maximum 1 on [1, 2].');
  });

  it('names two separate maxima, and says so when there is nothing to describe', () => {
    expect(phiText([0, 1, 2, 3, 4], [0, 2, 1, 2, 0], [0, 4])).toBe('φ has support [0, 4] and maximum 2 at x = 1 and at x = 3.');
    expect(phiText([], [], [0, 3])).toBe('No φ is drawn for this scheme.');
    // h = 0, N = 2, M = 2: the box on [1, 2].
    expect(phiText([0, 1, 1.5, 2, 3], [0, 0.5, 1, 0.5, 0], [1, 2])).toBe('φ has support [1, 2] and maximum 1 at x = 1.5.');
  });
});

describe('maskText', () => {
  it('lists every coefficient of the Chaikin mask [1, 3, 3, 1] / 4 with the dilation and the sum', () => {
    expect(maskText([0.25, 0.75, 0.75, 0.25], 2, 2)).toBe('4 mask coefficients, dilation M = 2, sum 2: a0 = 1/4, a1 = 3/4, a2 = 3/4, a3 = 1/4.');
  });

  it('says so when there is no mask', () => {
    expect(maskText([], 2, 0)).toBe('No mask is drawn for this scheme.');
  });
});
