import { describe, expect, it } from 'vitest';
import type { MaskInfo } from '../../../../src/core/types';
import { factorText, maskInfoRows, smoothnessText } from '../../../../src/ui/format/maskInfoRows';

// The cubic B-spline, N = 3, M = 2: [1, 4, 6, 4, 1]/8 = (1 + z)^4 / 8, support [0, 4], C².
const cubic: MaskInfo = {
  sum: 2,
  symmetric: true,
  positive: true,
  phaseSums: [1, 1],
  sumRule: true,
  support: [0, 4],
  supportLength: 4,
  factors: 4,
  converges: true,
  continuity: 'continuous',
  smoothness: 2,
  smoothnessExact: true,
  holder: { lower: 3, upper: 3 },
  test: 'φ is C²: the divided-difference scheme of order 2 is contractive, ‖S^1‖∞ = 0.5 < 1; not C³: …',
  polynomialDegree: 3,
  reproductionDegree: 1,
  shapePreserving: true,
  remainder: new Float64Array([0.125]),
  roots: [],
  totalPositivity: { proven: true, reason: 'B-splines are totally positive' },
};

// Pitolli N = 2, M = 2, h = 0.5: a single factor (1 + z), so S f does not preserve shape (Fig. 7).
const fig7: MaskInfo = {
  ...cubic,
  support: [0, 3],
  supportLength: 3,
  factors: 1,
  smoothness: 0,
  polynomialDegree: 0,
  reproductionDegree: 0,
  shapePreserving: false,
  totalPositivity: { proven: false, reason: 'outside the proven range' },
};

const valueOf = (info: MaskInfo, key: string, M = 2): string | undefined =>
  maskInfoRows(info, M).find((row) => row.key === key)?.value;

describe('maskInfoRows', () => {
  it('maskInfoRows shows the cubic B-spline as support [0, 4], C² and four factors (1 + z)', () => {
    expect(valueOf(cubic, 'support')).toBe('[0, 4]');
    // h = 0: the box on [1, 2] (M = 2), the hat on [0.5, 2.5] (M = 3).
    expect(valueOf({ ...cubic, support: [1, 2] }, 'support')).toBe('[1, 2]');
    expect(valueOf({ ...cubic, support: [0.5, 2.5] }, 'support')).toBe('[0.5, 2.5]');
    expect(valueOf(cubic, 'smoothness')).toMatch(/^C²: φ is C²: the divided-difference scheme of order 2 is contractive/);
    expect(valueOf(cubic, 'factors')).toBe('(1 + z)⁴ divides the symbol (r = 4)');
    expect(valueOf(cubic, 'reproduction')).toMatch(/degree ≤ 1/);
    expect(valueOf(cubic, 'shape')).toMatch(/^S f: proven: B-splines are totally positive, and x = Σ \(k \+ L\/2\) φ\(x − k\) with r = 4 ≥ 2 factors/);
    expect(valueOf(cubic, 'curve-shape')).toMatch(/^proven: .*φ is continuous, so a convex control polygon gives a convex curve/);
    expect(valueOf(cubic, 'tp')).toBe('proven: B-splines are totally positive');
  });

  it('maskInfoRows says that the Fig. 7 scheme does not preserve shape and gives the TP reason', () => {
    expect(valueOf(fig7, 'shape')).toMatch(/^S f: not proven: total positivity is not proven \(outside the proven range\), and S f reproduces only constants: r = 1 < 2.*N ≥ 5 − M/);
    expect(valueOf(fig7, 'reproduction')).toMatch(/constants only/);
    expect(valueOf(fig7, 'tp')).toBe('not proven: outside the proven range');
  });

  it('maskInfoRows gives the support from the mask and never says "yes" without a theorem', () => {
    for (const info of [cubic, fig7]) expect(valueOf(info, 'shape')).not.toMatch(/yes/);
  });

  it('maskInfoRows writes a single factor without an exponent', () => {
    expect(valueOf(fig7, 'factors')).toBe('(1 + z) divides the symbol (r = 1)');
  });

  it('maskInfoRows keys are unique, so a keyed join keeps each row', () => {
    const keys = maskInfoRows(cubic, 2).map((row) => row.key);
    expect(new Set(keys).size).toBe(keys.length);
  });
});

describe('factor and smoothness text', () => {
  it('factorText writes 1 + z + … + z^(M−1) for M = 2, 3 and 5', () => {
    expect(factorText(2)).toBe('(1 + z)');
    expect(factorText(3)).toBe('(1 + z + z²)');
    expect(factorText(5)).toBe('(1 + z + … + z⁴)');
  });

  it('smoothnessText writes C^r and calls r = −1 not continuous', () => {
    expect(smoothnessText(0)).toBe('C⁰');
    expect(smoothnessText(12)).toBe('C¹²');
    expect(smoothnessText(-1)).toBe('not continuous');
  });
});
