import { describe, expect, it } from 'vitest';
import { bsplineMask, gppMask, maskInfo, pitolliMask, refinableValues, type Mask } from '../../../../src/core/index';

const mask = (a: readonly number[], M: number, scale = 1): Mask => ({ coefficients: Float64Array.from(a, (v) => v / scale), dilation: M });
const s3 = Math.sqrt(3);
// Independent facts from the literature, not from the code: Dyn–Gregory–Levin's 4-point scheme (w = 1/16) is C¹ with
// Hölder exponent 2 and not C²; Daubechies' D4, scaled to Σ a = 2, is continuous with Hölder exponent 2 − log2(1 + √3).
const fourPoint = mask([-1, 0, 9, 16, 9, 0, -1], 2, 16);
const d4 = mask([1 + s3, 3 + s3, 3 - s3, 1 - s3], 2, 4);

describe('maskInfo: convergence and smoothness from the difference schemes', () => {
  it('the B-spline of degree N is C^(N−1) and not C^N, for every M', () => {
    for (const M of [2, 3, 4]) {
      for (let N = 1; N <= 14; N++) {
        const info = maskInfo(bsplineMask(N, M));
        expect([info.converges, info.continuity, info.smoothness, info.smoothnessExact]).toEqual([true, 'continuous', N - 1, true]);
        expect(info.holder!.lower).toBeCloseTo(N, 9);
      }
    }
  });

  it('the box is not continuous and its scheme does not converge, also shifted (h = 0, N = 2, M = 2)', () => {
    for (const m of [bsplineMask(0, 2), bsplineMask(0, 3), pitolliMask(0, 2, 2)]) {
      const info = maskInfo(m);
      expect([info.converges, info.continuity, info.smoothness]).toEqual([false, 'discontinuous', -1]);
      expect(info.test).toMatch(/does not converge/);
    }
  });

  it('the 4-point scheme is C¹ and not C², Hölder exponent 2 within the bounds', () => {
    const info = maskInfo(fourPoint);
    expect([info.converges, info.smoothness, info.smoothnessExact]).toEqual([true, 1, true]);
    expect(info.holder!.lower).toBeLessThanOrEqual(2);
    expect(info.holder!.upper).toBeGreaterThanOrEqual(2 - 1e-6);
    expect(info.test).toMatch(/φ is C¹.*not C²/);
  });

  it('Daubechies D4 is continuous, not C¹, Hölder exponent 2 − log2(1 + √3) ≈ 0.55 within the bounds', () => {
    const info = maskInfo(d4);
    expect([info.converges, info.continuity, info.smoothness, info.smoothnessExact]).toEqual([true, 'continuous', 0, true]);
    const alpha = 2 - Math.log2(1 + s3);
    expect(info.holder!.lower).toBeLessThanOrEqual(alpha);
    expect(info.holder!.upper).toBeGreaterThanOrEqual(alpha - 1e-9);
    expect(info.holder!.upper - info.holder!.lower).toBeLessThan(0.1);
  });

  it('pitolliMask(−0.3, 2, 2): φ is not bounded, and its exact values grow level after level', () => {
    const m = pitolliMask(-0.3, 2, 2);
    const info = maskInfo(m);
    expect([info.converges, info.continuity, info.smoothness]).toEqual([false, 'unbounded', -1]);
    expect(info.test).toMatch(/not bounded/);
    // The exact φ(i/2^J): its maximum grows (1.32, 1.94, 3.01, 4.89 at J = 4, 8, 12, 16, as issue 12 measured).
    const maxima = [4, 8, 12, 16].map((J) => refinableValues(m, J).y.reduce((a, b) => Math.max(a, b)));
    expect(maxima.map((v) => Number(v.toFixed(2)))).toEqual([1.32, 1.94, 3.01, 4.89]);
  });

  it('the Pitolli and GPP families have the smoothness the papers state, C^(N+M−4) and C^(m−2)', () => {
    for (const [h, N, M] of [[0.25, 3, 2], [0.5, 6, 3], [0.9, 9, 2], [0.75, 12, 3]] as const) {
      const info = maskInfo(pitolliMask(h, N, M));
      expect([info.smoothness, info.smoothnessExact]).toEqual([N + M - 4, true]);
    }
    expect(maskInfo(gppMask(6, 5.5)).smoothness).toBe(4);
  });

  it('a mask that breaks the sum rule does not converge, and the test names the phase sums', () => {
    const info = maskInfo(mask([0.5, 1, 0.5, 0], 2, 1 / 1.0));
    expect(info.sumRule).toBe(true);
    const broken = maskInfo(mask([0.25, 0.75, 0.75, 0.5], 2));
    expect([broken.sumRule, broken.converges, broken.smoothness]).toEqual([false, false, -1]);
    expect(broken.phaseSums).toEqual([1, 1.25]);
    expect(broken.test).toMatch(/phase sums 1, 1\.25/);
  });

  it('the support runs from the first to the last non-zero coefficient, over M − 1', () => {
    expect(maskInfo(pitolliMask(0, 2, 2)).support).toEqual([1, 2]);
    expect(maskInfo(pitolliMask(0, 2, 3)).support).toEqual([0.5, 2.5]);
    // Length 4 with M = 3: not 1 + a multiple of M − 1.
    const info = maskInfo(mask([1, 1, 1, 0], 3, 1));
    expect([info.support, info.supportLength]).toEqual([[0, 1], 2]);
    expect(maskInfo(mask([0, 1, 1, 1], 3)).support).toEqual([0.5, 1.5]);
  });
});
