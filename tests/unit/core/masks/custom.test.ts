import { describe, expect, it } from 'vitest';
import { customMask, integerValues, limitPoints, maskInfo, operatorValues, refinableValues } from '../../../../src/core/index';
import { phiExact, q, toNumber, ZERO, type Q } from '../exact';

/** A rational mask padded with zeros to a whole support, as exact fractions and as the core's mask. */
function rational(entries: readonly (readonly [number, number])[], M: number): { exact: Q[]; mask: ReturnType<typeof customMask> } {
  const exact = entries.map(([n, d]) => q(n, d));
  while ((exact.length - 1) % (M - 1) !== 0) exact.push(ZERO);
  return { exact, mask: customMask(entries.map(([n, d]) => n / d), M) };
}

/** |refinableValues − exact φ(i/M^J)| over all samples; the exact values come from the refinement equation in BigInt fractions. */
function phiError(entries: readonly (readonly [number, number])[], M: number, J: number): number {
  const { exact, mask } = rational(entries, M);
  const phi = refinableValues(mask, J).y;
  const reference = phiExact(exact, M, J).map(toNumber);
  expect(phi.length).toBe(reference.length);
  return Math.max(...reference.map((v, i) => Math.abs(v - phi[i]!)));
}

const FOUR_POINT = [[-1, 16], [0, 1], [9, 16], [1, 1], [9, 16], [0, 1], [-1, 16]] as const;
const S3 = Math.sqrt(3);

describe('custom masks: exact φ, limit points, S f and maskInfo', () => {
  it('the 4-point scheme: φ(i/2^J) exact to rounding, φ interpolatory (φ(3) = 1, 0 at the other integers)', () => {
    expect(phiError(FOUR_POINT, 2, 6)).toBeLessThan(1e-14);
    expect(Array.from(integerValues(customMask(FOUR_POINT.map(([n, d]) => n / d), 2)), (v) => v + 0)).toEqual([0, 0, 0, 1, 0, 0, 0]);
  });

  it('a non-symmetric mask and a mask whose support is not whole (K = 3, M = 3: φ on [0, 3/2]) are exact too', () => {
    expect(phiError([[1, 4], [1, 2], [3, 4], [1, 2]], 2, 8)).toBeLessThan(1e-14);
    expect(phiError([[1, 2], [1, 1], [1, 1], [1, 2]], 3, 5)).toBeLessThan(1e-14);
    const info = maskInfo(customMask([0.5, 1, 1, 0.5], 3));
    expect([info.support, info.supportLength]).toEqual([[0, 1.5], 2]);
    // φ vanishes past 3/2 on the padded grid [0, 2].
    const { x, y } = refinableValues(customMask([0.5, 1, 1, 0.5], 3), 4);
    x.forEach((t, i) => t > 1.5 && expect(y[i]).toBe(0));
  });

  it('Daubechies D4 scaled to the sum rule: φ(1) = (1 + √3)/2, φ(2) = (1 − √3)/2', () => {
    const phi = integerValues(customMask([1 + S3, 3 + S3, 3 - S3, 1 - S3].map((v) => v / 4), 2));
    expect(phi[1]).toBeCloseTo((1 + S3) / 2, 14);
    expect(phi[2]).toBeCloseTo((1 - S3) / 2, 14);
    expect([phi[0], phi[3]]).toEqual([0, 0]);
  });

  it('the 4-point limit curve passes through its control points, and S f reproduces cubics', () => {
    const mask = customMask(FOUR_POINT.map(([n, d]) => n / d), 2);
    const P = Float64Array.of(0, 0, 2, 1, 3, 3, 1, 4, -1, 2);
    const curve = limitPoints(P, mask, 3, { closed: true });
    // γ(t) = Σ P_k φ(t − k) with φ(3) = 1 and φ = 0 at the other integers: γ(j) = P_(j−3).
    for (let j = 0; j < 5; j++) {
      const k = (j - 3 + 5) % 5;
      expect(curve[2 * j * 8]).toBeCloseTo(P[2 * k]!, 14);
      expect(curve[2 * j * 8 + 1]).toBeCloseTo(P[2 * k + 1]!, 14);
    }
    const f = (x: number) => x ** 3 - 2 * x + 1;
    const { x, y } = operatorValues(f, mask, 4, [-2, 2]);
    x.forEach((t, i) => expect(Math.abs(y[i]! - f(t))).toBeLessThan(1e-12));
  });
});
