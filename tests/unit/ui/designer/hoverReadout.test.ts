import { describe, expect, it } from 'vitest';
import { bsplineMask, curvePoints, pitolliMask, refinableValues, supportLength, type Mask } from '../../../../src/core/index';
import { initialState } from '../../../../src/state/defaults';
import type { Design, Point } from '../../../../src/state/types';
import { readCurve, readingText } from '../../../../src/ui/designer/hoverReadout';
import { phiArguments } from '../../../../src/ui/designer/phiArguments';
import type { FrameResult } from '../../../../src/worker/protocol';

const hexagon: Point[] = [[0, 0], [3, 0], [4, 2], [2, 5], [-1, 3], [-2, 1]];
const PHI_LEVEL = 4;

/** The frame the worker would send for this design at `level` (only what the readout reads). */
function frameOf(design: Design, mask: Mask, level: number): FrameResult {
  const curve = curvePoints(Float64Array.from(design.points.flat()), mask, level, { closed: design.closed, ends: design.ends });
  return { type: 'frame', id: 1, mask: mask.coefficients, dilation: mask.dilation, curve, phi: refinableValues(mask, PHI_LEVEL), phiLevel: PHI_LEVEL, level } as unknown as FrameResult;
}

/** γ(t) = Σ_k P_k φ(t − k) from φ's exact samples, indices wrapping when closed: the curve's definition (19). */
function direct(design: Design, mask: Mask, t: number): Point {
  const { y: phi } = refinableValues(mask, PHI_LEVEL + 2);
  const grow = mask.dilation ** (PHI_LEVEL + 2);
  const n = design.points.length;
  let x = 0, y = 0;
  for (let k = Math.ceil(t - supportLength(mask)); k <= Math.floor(t); k++) {
    const j = design.closed ? ((k % n) + n) % n : k;
    const p = design.points[j];
    if (p === undefined) continue;
    const weight = phi[Math.round((t - k) * grow)]!;
    x += p[0] * weight;
    y += p[1] * weight;
  }
  return [x, y];
}

describe('readCurve', () => {
  for (const [name, mask] of [['cubic B-spline', bsplineMask(3, 2)], ['Pitolli h = 0.5, N = 2, M = 3', pitolliMask(0.5, 2, 3)]] as const) {
    for (const closed of [true, false]) {
      it(`reads at each drawn point of a ${closed ? 'closed' : 'open'} ${name} curve the t with γ(t) = Σ P_k φ(t − k)`, () => {
        const design: Design = { ...initialState().design, points: hexagon, closed };
        const frame = frameOf(design, mask, 2);
        for (let i = 0; i < frame.curve.length / 2; i++) {
          const point: Point = [frame.curve[2 * i]!, frame.curve[2 * i + 1]!];
          const reading = readCurve(frame, initialState(design), point, 1e-9)!;
          expect(reading.index).toBe(i);
          expect(reading.point).toEqual(point);
          const [x, y] = direct(design, mask, reading.t);
          expect(x).toBeCloseTo(point[0], 9);
          expect(y).toBeCloseTo(point[1], 9);
          // The φ values that take part are the weights of a partition of unity.
          expect(reading.phi.reduce((sum, [, value]) => sum + value, 0)).toBeCloseTo(1, 9);
        }
      });
    }
  }

  it('runs an interpolated open curve from t = 0 at P_0 to t = n − L + 1 at P_(n−1)', () => {
    const mask = bsplineMask(3, 2);
    const design: Design = { ...initialState().design, points: hexagon, closed: false, ends: 'interpolate' };
    const frame = frameOf(design, mask, 3);
    const state = initialState(design);
    expect(readCurve(frame, state, [0, 0], 1e-6)!.t).toBe(0);
    expect(readCurve(frame, state, [-2, 1], 1e-6)!.t).toBe(hexagon.length - supportLength(mask) + 1);
  });

  it('gives the curvature of a round curve as one over its radius, positive when it turns left', () => {
    const n = 24;
    const circle: Point[] = Array.from({ length: n }, (_, i) => [Math.cos((2 * Math.PI * i) / n), Math.sin((2 * Math.PI * i) / n)]);
    const design: Design = { ...initialState().design, points: circle, closed: true };
    const frame = frameOf(design, bsplineMask(3, 2), 3);
    for (const i of [0, 7, 100]) {
      const point: Point = [frame.curve[2 * i]!, frame.curve[2 * i + 1]!];
      const reading = readCurve(frame, initialState(design), point, 1e-9)!;
      expect(reading.kappa * Math.hypot(...point)).toBeCloseTo(1, 2);
    }
    const clockwise = { ...design, points: [...circle].reverse() };
    const reversed = frameOf(clockwise, bsplineMask(3, 2), 3);
    const point: Point = [reversed.curve[0]!, reversed.curve[1]!];
    expect(readCurve(reversed, initialState(clockwise), point, 1e-9)!.kappa).toBeLessThan(0);
  });

  it('reads nothing beyond reach, and writes t, γ(t) and κ(t) in one line', () => {
    const design: Design = { ...initialState().design, points: hexagon };
    const frame = frameOf(design, bsplineMask(3, 2), 2);
    expect(readCurve(frame, initialState(design), [100, 100], 1)).toBeNull();
    const reading = readCurve(frame, initialState(design), [frame.curve[0]!, frame.curve[1]!], 1)!;
    expect(readingText(reading)).toMatch(/^t = 0 · γ\(t\) = \(-?\d+(\.\d{1,4})?, -?\d+(\.\d{1,4})?\) · κ\(t\) = -?[\d.e+-]+$/);
  });
});

describe('phiArguments(t, L)', () => {
  it('lists every x in [0, L] that differs from t by a whole number', () => {
    expect(phiArguments(1.25, 3)).toEqual([0.25, 1.25, 2.25]);
    expect(phiArguments(7, 3)).toEqual([0, 1, 2, 3]);
    expect(phiArguments(-0.5, 2)).toEqual([0.5, 1.5]);
  });
});
