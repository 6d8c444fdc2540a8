import { describe, expect, it } from 'vitest';
import { makeMask } from '../../../src/schemes/index';
import { bbasis, propositionA } from '../../../src/worker/jobs/bbasis';
import { operator } from '../../../src/worker/jobs/operator';
import { runJob } from '../../../src/worker/jobs/registry';
import { PRESETS } from '../../../src/state/teach/analysis';

const pitolli = (h: number, M: number) => ({ family: 'pitolli', h, N: 2, M }) as const;
const bspline = (N: number, M = 2) => ({ family: 'bspline', N, M }) as const;

describe('operator job', () => {
  it('S f reproduces a line for a shape-preserving mask (two box factors), exactly to rounding', () => {
    const { curves } = operator({ schemes: [bspline(2), pitolli(0.5, 3)], expression: '2x - 1', interval: [-3, 4] });
    for (const curve of curves) {
      curve.values.x.forEach((x, i) => expect(curve.values.y[i]).toBeCloseTo(2 * x - 1, 12));
      // A reproduced line has second differences of rounding size only: none of them is a turn.
      expect(curve.shape.monotone.operator).toEqual({ count: 0, stable: true });
      expect(curve.shape.convex.operator).toEqual({ count: 0, stable: true });
      expect([curve.shape.monotone.outcome, curve.shape.convex.outcome]).toEqual(['kept', 'kept']);
    }
  });

  it('the zero tolerance is derived from rounding: above every difference of a reproduced line, far below a real bend', () => {
    const { curves } = operator({ schemes: [bspline(3), pitolli(0.5, 3)], expression: '1e6 * x + 3', interval: [-3, 4] });
    for (const curve of curves) {
      const y = curve.values.y;
      let worst = 0;
      for (let i = 2; i < y.length; i++) worst = Math.max(worst, Math.abs(y[i]! - 2 * y[i - 1]! + y[i - 2]!));
      expect(worst).toBeLessThanOrEqual(4 * curve.shape.tolerance);
      expect(curve.shape.tolerance).toBeLessThan(1e-12 * 5e6);
    }
    // x² is convex: its S f (exact to rounding) has second differences h² f″ = 2h² ≫ the tolerance, all positive.
    const parabola = operator({ schemes: [bspline(3)], expression: 'x^2', interval: [-3, 4] }).curves[0]!;
    expect(parabola.shape.convex).toMatchObject({ samples: 0, operator: { count: 0, stable: true }, outcome: 'kept' });
  });

  it('the samples are (ξ_k, f(ξ_k)) with ξ_k = k + L/2 in [a, b]: half-integers for L = 3', () => {
    const { curves } = operator({ schemes: [bspline(2)], expression: 'x^2', interval: [-2, 2] });
    expect(Array.from(curves[0]!.samples.x)).toEqual([-1.5, -0.5, 0.5, 1.5]);
    expect(Array.from(curves[0]!.samples.y)).toEqual([2.25, 0.25, 0.25, 2.25]);
  });

  it('Fig. 7: for f as in (10), S_{h,2,2} f loses convexity inside [−3.5, 3.5] at more places on every finer grid, S_{h,2,3} f keeps it', () => {
    const { curves } = operator({ schemes: [pitolli(0.5, 2), pitolli(0.5, 3)], expression: PRESETS.paper10.expression, interval: [-6, 6] });
    const [m2, m3] = curves;
    // The samples of (10) are 0, then concave, then 0: Δ² changes sign twice (+ at each kink, − inside).
    expect([m2!.shape.monotone.samples, m2!.shape.convex.samples]).toEqual([1, 2]);
    expect(m2!.shape.convex.outcome).toBe('lost');
    // φ_{0.5,2,2} is only C⁰, with corners at every dyadic point: the count is the grid's, not S f's.
    expect(m2!.shape.convex.operator.stable).toBe(false);
    const [from, to] = [Math.min(...m2!.shape.convex.lost.map(([a]) => a)), Math.max(...m2!.shape.convex.lost.map(([, b]) => b))];
    // Where f is concave, all of [−3, 3]; S f is nonzero at most L/2 = 1.5 beyond f's support.
    expect([from < -3, to > 3]).toEqual([true, true]);
    expect([from > -5, to < 5]).toEqual([true, true]);
    expect(m2!.shape.monotone.outcome).toBe('kept');
    expect(m3!.shape.convex).toMatchObject({ outcome: 'kept', operator: { count: 2, stable: true }, lost: [] });
  });

  it('at h = −0.5, N = 2, M = 3 S f of the monotone ramp is not monotone, and says where', () => {
    const { curves } = operator({ schemes: [{ family: 'pitolli', h: -0.5, N: 2, M: 3 }], expression: PRESETS.ramp.expression, interval: PRESETS.ramp.interval });
    const { monotone } = curves[0]!.shape;
    expect(monotone.samples).toBe(0);
    expect(monotone.outcome).toBe('lost');
    expect(monotone.lost.length).toBeGreaterThan(0);
    // The ramp bends at x = ±2: S f overshoots next to the bends, not in the middle.
    for (const [a, b] of monotone.lost) expect(Math.min(Math.abs(a), Math.abs(b))).toBeGreaterThan(1);
  });

  it('f is sampled on [a, b] as it is, infinite where it is (the nodes ξ_k of L = 3 miss the pole)', () => {
    const { f } = operator({ schemes: [bspline(2)], expression: '1/x', interval: [-1, 1] });
    expect(f.x[0]).toBe(-1);
    expect(f.x[f.x.length - 1]).toBe(1);
    expect(f.y[0]).toBe(-1);
    expect(f.y[(f.y.length - 1) / 2]).toBe(Infinity);
  });

  it('through runJob, a bad expression or an f undefined at a node fails with the message', () => {
    const bad = runJob({ type: 'job', id: 1, kind: 'operator', input: { schemes: [bspline(2)], expression: 'sin(x))', interval: [-1, 1] } });
    expect(bad).toEqual({ type: 'job', id: 1, kind: 'operator', ok: false, error: "unexpected ')' at column 7" });
    const nan = runJob({ type: 'job', id: 2, kind: 'operator', input: { schemes: [bspline(2)], expression: 'log(x)', interval: [-1, 1] } });
    expect(nan.ok).toBe(false);
    expect(!nan.ok && nan.error).toMatch(/^f\(ξ_k\) must be finite/);
  });
});

describe('bbasis job', () => {
  it('gppMask(3, 4) on [0, 4] has n = β − α + L − 1 = 7 functions that sum to 1, interpolate the ends and satisfy Prop. A', () => {
    const out = bbasis({ scheme: { family: 'gpp', m: 3, h: 4 }, alpha: 0, beta: 4 });
    expect(out.L).toBe(4);
    expect(out.n).toBe(7);
    expect(out.basis).toHaveLength(7);
    expect(out.shifted).toHaveLength(7);
    expect(out.partitionError).toBeLessThan(1e-12);
    expect(out.endPointError).toBeLessThan(1e-12);
    expect(out.minimum).toBeGreaterThan(-1e-12);
    expect(out.propositionA.holds).toBe(true);
  });

  it('the cubic B-spline on [0, 1] gives the Bernstein basis C(3,i) t^i (1−t)^(3−i)', () => {
    const out = bbasis({ scheme: bspline(3), alpha: 0, beta: 1 });
    const binomial = [1, 3, 3, 1];
    out.basis.forEach((b, i) => out.x.forEach((t, g) => expect(b[g]).toBeCloseTo(binomial[i]! * t ** i * (1 - t) ** (3 - i), 12)));
  });

  it('the shifted φ on the same grid are the start functions: the cubic B-spline 1/6, 2/3, 1/6 at x = α', () => {
    const out = bbasis({ scheme: bspline(3), alpha: 0, beta: 2 });
    expect(out.shifted.map((u) => u[0]!)).toEqual([expect.closeTo(1 / 6, 14), expect.closeTo(2 / 3, 14), expect.closeTo(1 / 6, 14), 0, 0]);
  });

  it('Proposition A fails for the start basis of shifted φ (it is not a B-basis) and holds for the eliminated one', () => {
    for (const scheme of [bspline(2), pitolli(0.5, 3), { family: 'gpp', m: 5, h: 6, l: 2 } as const]) {
      const out = bbasis({ scheme, alpha: 0, beta: 5 });
      const identity = out.shifted.map((_, i) => Float64Array.from(out.shifted, (_, j) => (i === j ? 1 : 0)));
      expect(propositionA(makeMask(scheme), out.shifted, identity).holds).toBe(false);
      expect(out.propositionA.holds).toBe(true);
    }
  });

  it('refuses masks with a_0 = 0 (h = 0) with the core\'s message', () => {
    const result = runJob({ type: 'job', id: 3, kind: 'bbasis', input: { scheme: pitolli(0, 2), alpha: 0, beta: 4 } });
    expect(result.ok).toBe(false);
    expect(!result.ok && result.error).toMatch(/a_0 and a_K must be nonzero/);
  });
});
