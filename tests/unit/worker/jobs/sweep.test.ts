import { describe, expect, it } from 'vitest';
import { MAX_SWEEP_SCHEMES } from '../../../../src/core/budgets';
import { sweep } from '../../../../src/worker/jobs/sweep';

const PI_C = Float64Array.from([0, 0, 1, 0, 0.5, 2 / 3, 1, 1, 0, 1]);
const CHAIKIN = { family: 'bspline', N: 2, M: 2 } as const;

function pointsOf(xy: Float64Array): [number, number][] {
  return Array.from({ length: xy.length / 2 }, (_, i) => [xy[2 * i]!, xy[2 * i + 1]!]);
}

function expectSameSet(actual: [number, number][], expected: [number, number][]): void {
  expect(actual).toHaveLength(expected.length);
  for (const p of expected) expect(actual.some((q) => Math.hypot(p[0] - q[0], p[1] - q[1]) < 1e-14), `(${p.join(', ')})`).toBe(true);
}

describe('sweep job', () => {
  it('sweep([Chaikin], Π_c, level 0) gives the edge midpoints: φ(1) = φ(2) = 1/2', () => {
    const [item] = sweep({ schemes: [CHAIKIN], points: PI_C, closed: true, level: 0, phiLevel: 0 });
    const P = pointsOf(PI_C);
    const midpoints = P.map((p, k) => {
      const q = P[(k + 1) % P.length]!;
      return [(p[0] + q[0]) / 2, (p[1] + q[1]) / 2] as [number, number];
    });
    expectSameSet(pointsOf(item!.curve), midpoints);
    expect(Array.from(item!.phi.y)).toEqual([0, 0.5, 0.5, 0]);
    expect(Array.from(item!.mask)).toEqual([0.25, 0.75, 0.75, 0.25]);
  });

  it('sweep with polygons = 1 returns Chaikin’s level-1 polygon: 3/4 P_k + 1/4 P_(k±1) (11)', () => {
    const [item] = sweep({ schemes: [CHAIKIN], points: PI_C, closed: true, level: 3, phiLevel: 2, polygons: 1 });
    const P = pointsOf(PI_C);
    const cut: [number, number][] = [];
    P.forEach((p, k) => {
      const q = P[(k + 1) % P.length]!;
      cut.push([0.75 * p[0] + 0.25 * q[0], 0.75 * p[1] + 0.25 * q[1]], [0.25 * p[0] + 0.75 * q[0], 0.25 * p[1] + 0.75 * q[1]]);
    });
    expect(item!.levels).toHaveLength(1);
    expectSameSet(pointsOf(item!.levels[0]!), cut);
    expect(item!.curve.length).toBe(2 * 5 * 2 ** 3);
  });

  it('sweep over h gives one item per scheme, each mask summing to M and φ summing to 1 over its integer shifts', () => {
    const schemes = [0.25, 0.5, 0.75, 1].map((h) => ({ family: 'pitolli', h, N: 2, M: 3 }) as const);
    const items = sweep({ schemes, points: PI_C, closed: true, level: 2, phiLevel: 2 });
    expect(items.map((item) => item.scheme)).toEqual(schemes);
    for (const item of items) {
      expect(item.mask.reduce((a, b) => a + b, 0)).toBeCloseTo(3, 14);
      // φ on [0, 3] at the level-2 grid: the integer shifts sum to 1 at x = 1/9.
      const { x, y } = item.phi;
      const shifts = [0, 1, 2].map((s) => y[x.findIndex((t) => Math.abs(t - (1 / 9 + s)) < 1e-12)]!);
      expect(shifts.reduce((a, b) => a + b, 0)).toBeCloseTo(1, 14);
    }
  });

  it('sweep refuses more than MAX_SWEEP_SCHEMES (four pins and eight h values) and too few points with a RangeError', () => {
    expect(MAX_SWEEP_SCHEMES).toBe(12);
    expect(() => sweep({ schemes: Array.from({ length: 13 }, () => CHAIKIN), points: PI_C, closed: true, level: 1, phiLevel: 1 })).toThrow(RangeError);
    expect(() => sweep({ schemes: [CHAIKIN], points: Float64Array.from([0, 0]), closed: false, level: 1, phiLevel: 1 })).toThrow(RangeError);
  });
});
