// Shared by the curveToBezier test files, split so that the property tests of the families run beside the rest.
import fc from 'fast-check';
import { expect, it } from 'vitest';
import { curvePoints, curveToBezier } from '../../../../src/core/index';
import type { Mask } from '../../../../src/core/index';

export const PI_C = Float64Array.of(0, 0, 1, 0, 0.5, 2 / 3, 1, 1, 0, 1);

export function cubicAt(s: Float64Array, k: number, u: number): [number, number] {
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
export function twoSided(segments: Float64Array, exact: Float64Array, closed: boolean): number {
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

/** The exact points at the first level whose spacing is at most `spacing`: fine enough to check a tolerance. */
export function exactAtSpacing(points: Float64Array, mask: Mask, closed: boolean, spacing: number): Float64Array {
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

/** The property test of a family's mask: random polygons, closed or open, at two tolerances. */
export function fitsRandomPolygons(name: string, mask: Mask): void {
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
