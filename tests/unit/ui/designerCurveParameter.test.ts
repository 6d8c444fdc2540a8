import { describe, expect, it } from 'vitest';
import { bsplineMask, limitPoints, openCurveEPI, pitolliMask, refinableValues, supportLength, type Mask } from '../../../src/core/index';
import { curveParameter, phiArguments, type CurveLayout } from '../../../src/ui/designer/curveParameter';

const points = Float64Array.from([0, 0, 3, 0, 4, 2, 2, 5, -1, 3, -2, 1]);
const n = points.length / 2;

/** γ(t) = Σ_k P_k φ(t − k), summed directly from φ's exact samples on the grid M^−J Z (indices wrap when closed). */
function direct(mask: Mask, level: number, t: number, closed: boolean): [number, number] {
  const { y: phi } = refinableValues(mask, level);
  const grow = mask.dilation ** level;
  const L = supportLength(mask);
  let x = 0, y = 0;
  for (let k = Math.ceil(t - L); k <= Math.floor(t); k++) {
    const j = closed ? ((k % n) + n) % n : k;
    if (j < 0 || j >= n) continue;
    const weight = phi[Math.round((t - k) * grow)]!;
    x += points[2 * j]! * weight;
    y += points[2 * j + 1]! * weight;
  }
  return [x, y];
}

describe('curveParameter(i, layout)', () => {
  for (const [name, mask] of [['cubic B-spline', bsplineMask(3, 2)], ['Pitolli h = 0.5, N = 2, M = 3', pitolliMask(0.5, 2, 3)]] as const) {
    for (const closed of [true, false]) {
      it(`places the drawn points of a ${closed ? 'closed' : 'open'} ${name} curve at γ(t) = Σ P_k φ(t − k)`, () => {
        const level = 2;
        const curve = limitPoints(points, mask, level, { closed });
        const layout: CurveLayout = { dilation: mask.dilation, level, support: supportLength(mask), closed, ends: 'free' };
        for (let i = 0; i < curve.length / 2; i++) {
          const [x, y] = direct(mask, level, curveParameter(i, layout), closed);
          expect(curve[2 * i]).toBeCloseTo(x, 10);
          expect(curve[2 * i + 1]).toBeCloseTo(y, 10);
        }
      });
    }
  }

  it('runs an interpolated open curve over [0, n − L + 1], from P_0 to P_(n−1)', () => {
    const mask = bsplineMask(3, 2);
    const level = 3;
    const curve = openCurveEPI(points, mask, level);
    const layout: CurveLayout = { dilation: 2, level, support: supportLength(mask), closed: false, ends: 'interpolate' };
    const last = curve.length / 2 - 1;
    expect(curveParameter(0, layout)).toBe(0);
    expect(curveParameter(last, layout)).toBe(n - supportLength(mask) + 1);
    expect([curve[0], curve[1]]).toEqual([expect.closeTo(0, 10), expect.closeTo(0, 10)]);
    expect([curve[2 * last], curve[2 * last + 1]]).toEqual([expect.closeTo(-2, 10), expect.closeTo(1, 10)]);
  });
});

describe('phiArguments(t, L)', () => {
  it('lists every x in [0, L] that differs from t by a whole number', () => {
    expect(phiArguments(1.25, 3)).toEqual([0.25, 1.25, 2.25]);
    expect(phiArguments(7, 3)).toEqual([0, 1, 2, 3]);
    expect(phiArguments(-0.5, 2)).toEqual([0.5, 1.5]);
  });
});
