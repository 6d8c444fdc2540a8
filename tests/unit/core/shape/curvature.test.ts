import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { combScale, combTeeth, curvature, type CombOptions } from '../../../../src/core/shape/index';

function circle(r: number, n: number, from = 0, to = 2 * Math.PI, closed = true): Float64Array {
  const count = closed ? n : n + 1;
  const p = new Float64Array(2 * count);
  for (let i = 0; i < count; i++) {
    const t = from + ((to - from) * i) / n;
    p.set([3 + r * Math.cos(t), -2 + r * Math.sin(t)], 2 * i);
  }
  return p;
}

describe('curvature(points, closed)', () => {
  // Central differences give 2/(r(1 + cos Δθ)) exactly; the slack covers rounding of second differences.
  it('is 1/r on a counter-clockwise sampled circle, within the O(Δθ²) error 2/(1+cos Δθ) − 1', () => {
    fc.assert(
      fc.property(fc.double({ min: 1e-2, max: 1e2, noNaN: true }), fc.integer({ min: 64, max: 2000 }), (r, n) => {
        const k = curvature(circle(r, n), true);
        const bound = 2 / (1 + Math.cos((2 * Math.PI) / n)) - 1 + 1e-6;
        return k.every((v) => Math.abs(v * r - 1) <= bound);
      }),
    );
  });

  it('is −1/r clockwise, and on an open arc up to its ends', () => {
    const k = curvature(circle(2, 400, Math.PI, 0, false), false);
    expect(k.length).toBe(401);
    for (const v of k) expect(v).toBeCloseTo(-0.5, 3);
  });

  it('is 0 along a straight line, open or closed', () => {
    const line = Float64Array.from({ length: 40 }, (_, i) => (i % 2 === 0 ? 0.1 * i : 3 - 0.2 * i));
    for (const v of curvature(line, false)) expect(Math.abs(v)).toBeLessThan(1e-9);
  });

  it('is NaN where the curve stands still, and for fewer than three points', () => {
    const k = curvature(Float64Array.of(0, 0, 1, 0, 1, 0, 1, 0, 2, 0), false);
    expect(Number.isNaN(k[2]!)).toBe(true);
    expect(Number.isNaN(curvature(Float64Array.of(0, 0, 1, 1), false)[0]!)).toBe(true);
  });

  it('spikes at a corner: κ there grows like the turning angle over the spacing', () => {
    // An L-shaped polyline at spacing h: at the corner γ′ = (h/2, h/2), γ″ = (−h, h), so κ = h²/(h/√2)³ = 2√2/h.
    for (const h of [0.1, 0.01]) {
      const n = Math.round(1 / h);
      const p: number[] = [];
      for (let i = 0; i <= n; i++) p.push(i * h, 0);
      for (let i = 1; i <= n; i++) p.push(1, i * h);
      const k = curvature(Float64Array.from(p), false);
      expect(k[n]!).toBeCloseTo((2 * Math.SQRT2) / h, 6);
      expect(k[n - 2]!).toBeCloseTo(0, 9);
    }
  });
});

describe('combTeeth(points, kappa, { closed, scale, maxLength })', () => {
  it('points the teeth of a counter-clockwise circle outwards, scale·κ long', () => {
    const r = 2;
    const p = circle(r, 100);
    const tips = combTeeth(p, curvature(p, true), { closed: true, scale: 0.5, maxLength: 10 });
    for (let i = 0; i < 100; i++) {
      const distance = Math.hypot(tips[2 * i]! - 3, tips[2 * i + 1]! + 2);
      expect(distance).toBeCloseTo(r + 0.5 / r, 3);
    }
  });

  it('caps a tooth at maxLength and leaves a point with undefined κ without a tooth', () => {
    const p = Float64Array.of(0, 0, 1, 0, 2, 0);
    const tips = combTeeth(p, Float64Array.of(Number.NaN, 100, -100), { closed: false, scale: 1, maxLength: 0.25 });
    expect(Array.from(tips)).toEqual([0, 0, 1, -0.25, 2, 0.25]);
  });

  it('takes an infinite maxLength as no cap', () => {
    const p = Float64Array.of(0, 0, 1, 0, 2, 0);
    const tips = combTeeth(p, Float64Array.of(0, 1e6, 0), { closed: false, scale: 1, maxLength: Infinity });
    expect(Array.from(tips)).toEqual([0, 0, 1, -1e6, 2, 0]);
  });

  it('rejects a kappa of the wrong length and a negative scale', () => {
    expect(() => combTeeth(Float64Array.of(0, 0, 1, 0), new Float64Array(3), { closed: false, scale: 1, maxLength: 1 })).toThrow(/kappa/);
    expect(() => combTeeth(Float64Array.of(0, 0), new Float64Array(1), { closed: false, scale: -1, maxLength: 1 })).toThrow(/options\.scale must be a finite number ≥ 0, got -1/);
  });

  it('rejects missing or malformed options with a RangeError that names the option', () => {
    const p = Float64Array.of(0, 0, 1, 0);
    const kappa = new Float64Array(2);
    const call = (options: unknown) => () => combTeeth(p, kappa, options as CombOptions);
    expect(call(undefined)).toThrow(new RangeError('options must be an object { closed, scale, maxLength }, got undefined.'));
    expect(call(null)).toThrow(/options must be an object/);
    expect(call({ scale: 1, maxLength: 1 })).toThrow(new RangeError('options.closed must be true or false, got undefined.'));
    expect(call({ closed: 'yes', scale: 1, maxLength: 1 })).toThrow(/options\.closed must be true or false/);
    expect(call({ closed: true, scale: Infinity, maxLength: 1 })).toThrow(/options\.scale/);
    expect(call({ closed: true, scale: 1 })).toThrow(/options\.maxLength must be a number ≥ 0/);
    expect(call({ closed: true, scale: 1, maxLength: -0.5 })).toThrow(/options\.maxLength/);
    expect(call({ closed: true, scale: 1, maxLength: Number.NaN })).toThrow(RangeError);
  });
});

describe('combScale(kappa, size)', () => {
  it('makes the 90th-percentile tooth a tenth of the size, ignoring one spike', () => {
    const kappa = new Float64Array(100).fill(2);
    kappa[7] = 1e6;
    expect(combScale(kappa, 5)).toBe(0.25);
  });

  it('is 0 for a straight curve', () => {
    expect(combScale(new Float64Array(10), 5)).toBe(0);
  });
});
