import { describe, expect, it } from 'vitest';
import { curvePoints, pitolliMask } from '../../../../src/core/index';
import { fitPath, perSpanPieces, type Piece } from '../../../../src/core/bezier/fitPath';
import { lawsonCubic, placeWeighted } from '../../../../src/core/bezier/minimaxCubic';
import type { SampledCurve } from '../../../../src/core/bezier/sampledCurve';

const PI_C = Float64Array.of(0, 0, 1, 0, 0.5, 2 / 3, 1, 1, 0, 1);
const mask = pitolliMask(0.5, 2, 3);
const level = 6;
const D = 3 ** level;
const curve = (closed: boolean): SampledCurve => {
  const xy = curvePoints(PI_C, mask, level, { closed });
  return { xy, count: xy.length / 2, closed };
};
// A coarse tolerance (0.4 px at 800 px): quick, and still more than one cubic per span.
const target = 0.0005;

function chained(pieces: Piece[], from: number, length: number): void {
  expect(pieces[0]!.i0).toBe(from);
  for (let k = 1; k < pieces.length; k++) expect(pieces[k]!.i0).toBe(pieces[k - 1]!.i1);
  expect(pieces.at(-1)!.i1 - from).toBe(length);
}

describe('fitPath', () => {
  it('covers a closed curve once around, each piece starting where the last ended, from a start it tried', () => {
    const c = curve(true);
    const pieces = fitPath(c, target, D);
    chained(pieces, pieces[0]!.i0, c.count);
    expect(pieces.length).toBeGreaterThan(5);
  });

  it('covers an open curve from its first sample to its last', () => {
    const c = curve(false);
    chained(fitPath(c, target, D), 0, c.count - 1);
  });
});

describe('perSpanPieces', () => {
  it('stops (null) exactly when it would have at least the pieces asked for, and is otherwise the whole cover', () => {
    const c = curve(true);
    const full = perSpanPieces(c, target, D)!;
    chained(full, 0, c.count);
    expect(perSpanPieces(c, target, D, full.length)).toBeNull();
    const again = perSpanPieces(c, target, D, full.length + 1)!;
    expect(again.map((p) => [p.i0, p.i1])).toEqual(full.map((p) => [p.i0, p.i1]));
  });
});

describe('lawsonCubic', () => {
  it('lowers the largest distance of a least-squares cubic with corrected parameters over a rough stretch, ends kept', () => {
    const c = curve(true);
    // A third of a span about its least smooth point, s + 1/2: least squares spreads its error unevenly there.
    const i0 = Math.round(D / 3), i1 = Math.round((2 * D) / 3), J = 48;
    const at = Int32Array.from({ length: J + 1 }, (_, j) => i0 + Math.round((j * (i1 - i0)) / J));
    const xy = new Float64Array(2 * (J + 1));
    at.forEach((i, j) => xy.set([c.xy[2 * i]!, c.xy[2 * i + 1]!], 2 * j));
    const u = Float64Array.from({ length: J + 1 }, (_, j) => j / J);
    const cubic = Float64Array.of(xy[0]!, xy[1]!, 0, 0, 0, 0, xy[2 * J]!, xy[2 * J + 1]!);
    placeWeighted(cubic, xy, u, null);
    // One round is least squares then a parameter correction: ten of them are Schneider's fit without tangents.
    for (let round = 0; round < 10; round++) lawsonCubic(cubic, c, at, u, 1, 0);
    const before = largest(cubic, xy);
    const after = lawsonCubic(cubic, c, at, u, 30, 0);
    expect(after).toBeLessThan(0.5 * before);
    expect(largest(cubic, xy)).toBeLessThanOrEqual(after * 1.0001);
    expect([cubic[0], cubic[1], cubic[6], cubic[7]]).toEqual([xy[0], xy[1], xy[2 * J], xy[2 * J + 1]]);
  });
});

/** The largest distance from the points to the cubic, by brute force over 4000 of its points. */
function largest(cubic: Float64Array, xy: Float64Array): number {
  const path: number[] = [];
  for (let k = 0; k <= 4000; k++) {
    const u = k / 4000, v = 1 - u;
    const w = [v * v * v, 3 * v * v * u, 3 * v * u * u, u * u * u];
    path.push(w.reduce((s, b, j) => s + b * cubic[2 * j]!, 0), w.reduce((s, b, j) => s + b * cubic[2 * j + 1]!, 0));
  }
  let worst = 0;
  for (let i = 0; i < xy.length; i += 2) {
    let best = Infinity;
    for (let k = 0; k < path.length; k += 2) best = Math.min(best, Math.hypot(path[k]! - xy[i]!, path[k + 1]! - xy[i + 1]!));
    worst = Math.max(worst, best);
  }
  return worst;
}
