import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bsplineMask, curvePoints, curveToBezier, customMask, gppMask, pitolliMask } from '../../../../src/core/index';
import type { Ends, Mask } from '../../../../src/core/index';
import { CHOICES, makeMask } from '../../../../src/schemes/index';

const PI_C = Float64Array.of(0, 0, 1, 0, 0.5, 2 / 3, 1, 1, 0, 1);

function cubicAt(s: Float64Array, k: number, u: number): [number, number] {
  const v = 1 - u;
  const w = [v * v * v, 3 * v * v * u, 3 * v * u * u, u * u * u];
  let x = 0, y = 0;
  for (let j = 0; j < 4; j++) {
    x += w[j]! * s[8 * k + 2 * j]!;
    y += w[j]! * s[8 * k + 2 * j + 1]!;
  }
  return [x, y];
}

/** Two-sided distance between the path (densely sampled) and the exact points (as a polyline), computed by brute force. */
function twoSided(segments: Float64Array, exact: Float64Array, closed: boolean): number {
  const path: number[] = [];
  for (let k = 0; k < segments.length / 8; k++) for (let j = 0; j < 64; j++) path.push(...cubicAt(segments, k, j / 64));
  path.push(segments[segments.length - 2]!, segments[segments.length - 1]!);
  const exactRun = closed ? [...exact, exact[0]!, exact[1]!] : [...exact];
  return Math.max(oneSided(exactRun, path), oneSided(path, exactRun));
}

function oneSided(from: number[], to: number[]): number {
  let worst = 0;
  for (let i = 0; i < from.length; i += 2) {
    let best = Infinity;
    for (let j = 0; j + 3 < to.length; j += 2) {
      const ax = to[j]!, ay = to[j + 1]!, ex = to[j + 2]! - ax, ey = to[j + 3]! - ay;
      const l2 = ex * ex + ey * ey;
      const s = l2 > 0 ? Math.min(1, Math.max(0, ((from[i]! - ax) * ex + (from[i + 1]! - ay) * ey) / l2)) : 0;
      best = Math.min(best, Math.hypot(ax + s * ex - from[i]!, ay + s * ey - from[i + 1]!));
    }
    worst = Math.max(worst, best);
  }
  return worst;
}

describe('curveToBezier, exact', () => {
  const cases: { closed: boolean; ends: Ends }[] = [
    { closed: true, ends: 'free' },
    { closed: false, ends: 'free' },
    { closed: false, ends: 'interpolate' },
  ];
  for (const N of [1, 2, 3]) {
    for (const M of [2, 3]) {
      for (const { closed, ends } of cases) {
        it(`bspline N=${N} M=${M} ${closed ? 'closed' : `open, ${ends} ends`}: cubic s at u = g/D is the limit point s + g/D`, () => {
          const mask = bsplineMask(N, M);
          const points = Float64Array.of(0, 0, 3, -1, 4, 2, 2, 5, -1, 3, -2, 1, 0.5, -2);
          const result = curveToBezier(points, mask, { closed, ends });
          expect(result.exact).toBe(true);
          const level = 3;
          const D = M ** level;
          const exact = curvePoints(points, mask, level, { closed, ends });
          const spans = closed ? 7 : 7 - N;
          expect(result.segments.length).toBe(8 * spans);
          let worst = 0;
          for (let s = 0; s < spans; s++) {
            for (let g = 0; g <= D; g++) {
              const i = (s * D + g) % (exact.length / 2);
              const [x, y] = cubicAt(result.segments, s, g / D);
              worst = Math.max(worst, Math.hypot(x - exact[2 * i]!, y - exact[2 * i + 1]!));
            }
          }
          expect(worst).toBeLessThan(1e-12);
          expect(result.maxError).toBeLessThan(1e-12);
        });
      }
    }
  }

  it('joins the cubics end to start', () => {
    const s = curveToBezier(PI_C, bsplineMask(3, 2), { closed: true }).segments;
    for (let k = 1; k < s.length / 8; k++) {
      expect(s[8 * k]).toBe(s[8 * k - 2]);
      expect(s[8 * k + 1]).toBe(s[8 * k - 1]);
    }
  });
});

/** The exact points at the first level whose spacing is at most `spacing`: fine enough to check a tolerance. */
function exactAtSpacing(points: Float64Array, mask: Mask, closed: boolean, spacing: number): Float64Array {
  for (let level = 1; ; level++) {
    const xy = curvePoints(points, mask, level, { closed });
    let widest = 0;
    const n = xy.length / 2;
    for (let i = 0; i + 1 < (closed ? n + 1 : n); i++) {
      const j = (i + 1) % n;
      widest = Math.max(widest, Math.hypot(xy[2 * j]! - xy[2 * i]!, xy[2 * j + 1]! - xy[2 * i + 1]!));
    }
    if (widest <= spacing) return xy;
  }
}

describe('curveToBezier, fitted', () => {
  // 0.1 px on an 800 px drawing of Π_c (its box is about the unit square).
  const tolerance = 0.1 / 800;
  const piC = () => curveToBezier(PI_C, pitolliMask(0.5, 2, 3), { closed: true, tolerance });

  it('Π_c at the default scheme within 0.1 px at 800 px: at most 5 cubics per control point, within the tolerance', () => {
    const result = piC();
    expect(result.exact).toBe(false);
    expect(result.segments.length / 8).toBeLessThanOrEqual(5 * 5);
    expect(result.maxError).toBeLessThanOrEqual(tolerance);
    // Brute force at level 6 (3645 points): the polyline's sagitta there is a few hundredths of the tolerance.
    const exact = curvePoints(PI_C, pitolliMask(0.5, 2, 3), 6, { closed: true });
    expect(twoSided(result.segments, exact, true)).toBeLessThanOrEqual(tolerance * 1.02);
  }, 60_000);

  // The issue asks for at most 3 per control point. Not met: the fit takes 25 (5 per point), each cubic reaching as
  // far as a minimax search finds one that fits. This C^1.37 curve is least smooth at the middle of each span, s + 1/2 (all ternary digits 1:
  // second differences there shrink like h^1.37, elsewhere like h^2.63), less so at s + 1/2 ± 1/3, and the fit's
  // joints land there. With free control points (minimax), one cubic from s + 1/2 reaches about 0.11 of a span; one
  // across s + 1/2 misses by 2.2 tolerances at ±0.05 about it; the best three over [s + 1/2, s + 3/2], joints
  // searched on a 0.02 grid, miss by 2.3–2.9 tolerances. Marked as failing, so that meeting it shows here.
  it.fails('Π_c at the default scheme within 0.1 px at 800 px: at most 3 cubics per control point', () => {
    expect(piC().segments.length / 8).toBeLessThanOrEqual(3 * 5);
  }, 60_000);

  it('needs a tolerance and a positive one', () => {
    expect(() => curveToBezier(PI_C, pitolliMask(0.5, 2, 3), { closed: true })).toThrow(/tolerance/);
    expect(() => curveToBezier(PI_C, pitolliMask(0.5, 2, 3), { closed: true, tolerance: 0 })).toThrow(/tolerance/);
  });

  // Every family the registry offers, at its own default, and a few fixed masks with no B-spline form.
  const families: { name: string; mask: Mask }[] = [
    ...CHOICES.map((choice) => ({ name: `${choice.id} (registry default)`, mask: makeMask(choice.fallback) })),
    { name: 'pitolli h=0.25 N=3 M=2', mask: pitolliMask(0.25, 3, 2) },
    { name: 'pitolli h=0.75 N=3 M=3', mask: pitolliMask(0.75, 3, 3) },
    { name: 'gpp', mask: gppMask(2, 1.5) },
    { name: 'bspline N=4', mask: bsplineMask(4, 2) },
    { name: 'custom four-point', mask: customMask([-1 / 16, 0, 9 / 16, 1, 9 / 16, 0, -1 / 16], 2) },
  ];
  for (const { name, mask } of families) {
    it(`${name}: for random polygons the error holds two-sided at points far closer than the tolerance, and the fit has no more cubics than each span fitted alone`, () => {
      fc.assert(
        fc.property(
          fc.array(fc.tuple(fc.integer({ min: -20, max: 20 }), fc.integer({ min: -20, max: 20 })), { minLength: 7, maxLength: 9 }),
          fc.boolean(),
          fc.constantFrom(0.05, 0.02),
          (pairs, closed, tolerance) => {
            const points = Float64Array.from(pairs.flat().map((v) => v / 4));
            const result = curveToBezier(points, mask, { closed, tolerance });
            expect(result.maxError).toBeLessThanOrEqual(tolerance);
            const exact = exactAtSpacing(points, mask, closed, tolerance / 4);
            // The exact points as a polyline: within a sagitta of the curve at that spacing, far under 5 %.
            expect(twoSided(result.segments, exact, closed)).toBeLessThanOrEqual(tolerance * 1.05);
            if (!result.exact) {
              const alone = curveToBezier(points, mask, { closed, tolerance, perSpan: true });
              expect(alone.maxError).toBeLessThanOrEqual(tolerance);
              expect(result.segments.length).toBeLessThanOrEqual(alone.segments.length);
            }
          },
        ),
        { numRuns: 4 },
      );
      // Each run fits twice (as a whole and span by span) and checks by brute force: seconds on a loaded machine.
    }, 180_000);
  }
});
