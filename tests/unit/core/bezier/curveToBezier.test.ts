import { describe, expect, it } from 'vitest';
import { bsplineMask, curvePoints, curveToBezier, pitolliMask } from '../../../../src/core/index';
import type { Ends } from '../../../../src/core/index';
import { cubicAt, PI_C, twoSided } from './bezierChecks';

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

  // The issue asks for at most 3 per control point. Not met, nor, as far as measured, reachable by any cubic path at
  // this tolerance (docs/math.md, "How many"): the fit takes 25 (5 per point). This C^1.37 curve is least smooth at
  // the middle of each span, s + 1/2 (all ternary digits 1: second differences there shrink like h^1.37, elsewhere
  // like h^2.63), and the fit's joints land there. One minimax cubic over [s + 1/2, s + 5/6] or [s + 1/6, s + 1/2]
  // misses by 1.2–2.8 tolerances even with its ends free to leave the curve (freeing them lowers the error by
  // 2–15 %), and covers by such cubics, ends free and unshared (a relaxation of every path), still need 23. Marked as
  // failing, so that a change of the scheme's default or of the tolerance that meets it shows here.
  it.fails('Π_c at the default scheme within 0.1 px at 800 px: at most 3 cubics per control point', () => {
    expect(piC().segments.length / 8).toBeLessThanOrEqual(3 * 5);
  }, 60_000);

  it('needs a tolerance and a positive one', () => {
    expect(() => curveToBezier(PI_C, pitolliMask(0.5, 2, 3), { closed: true })).toThrow(/tolerance/);
    expect(() => curveToBezier(PI_C, pitolliMask(0.5, 2, 3), { closed: true, tolerance: 0 })).toThrow(/tolerance/);
  });
});
