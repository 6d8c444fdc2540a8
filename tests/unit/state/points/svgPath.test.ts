import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { Affine } from '../../../../src/state/points/svgPath';
import { MAX_SEGMENTS } from '../../../../src/state/points/curvePath';
import { compose, parseTransform } from '../../../../src/state/points/svgTransform';
import { pointsFromPath, type Imported } from '../../../../src/state/points/text';
import type { Point } from '../../../../src/state/types';

const small = fc.integer({ min: -1000, max: 1000 });
const vertices = fc.array(fc.tuple(small, small), { minLength: 2, maxLength: 30 });

const polygonOf = (result: Imported) => {
  if (!result.ok || !('points' in result)) throw new Error(result.ok ? 'gave a path' : result.error);
  return result;
};
const pathOf = (result: Imported) => {
  if (!result.ok || !('path' in result)) throw new Error(result.ok ? 'gave a polygon' : result.error);
  return result.path;
};
const refusal = (d: string): string => {
  const result = pointsFromPath(d);
  if (result.ok) throw new Error(`accepted ${d}`);
  return result.error;
};

/** y mirrored within the vertices' own y range, as the import promises. */
const mirrored = (list: readonly (readonly [number, number])[]): Point[] => {
  const ys = list.map(([, y]) => y);
  const [top, bottom] = [Math.min(...ys), Math.max(...ys)];
  return list.map(([x, y]) => [x, top + bottom - y + 0]);
};

/** The same polygon written with relative commands only. */
function relative(list: readonly (readonly [number, number])[]): string {
  let [x, y] = [0, 0];
  return list
    .map(([u, v], i) => {
      const part = `${i === 0 ? 'm' : 'l'}${u - x},${v - y}`;
      [x, y] = [u, v];
      return part;
    })
    .join(' ');
}

const distinct = (list: readonly (readonly [number, number])[]) => list.filter(([x, y], i) => i === 0 || x !== list[i - 1]![0] || y !== list[i - 1]![1]);

describe('pointsFromPath: straight paths', () => {
  it('gives the vertices of absolute and relative M/L paths, y mirrored within their range, closed by Z', () => {
    fc.assert(
      fc.property(vertices.map(distinct).filter((l) => l.length >= 2 && (l[0]![0] !== l[l.length - 1]![0] || l[0]![1] !== l[l.length - 1]![1])), fc.boolean(), (list, closed) => {
        const absolute = `M${list.map(([x, y]) => `${x} ${y}`).join(' L')}${closed ? 'Z' : ''}`;
        expect(polygonOf(pointsFromPath(absolute))).toMatchObject({ points: mirrored(list), closed });
        expect(polygonOf(pointsFromPath(`${relative(list)}${closed ? 'z' : ''}`))).toMatchObject({ points: mirrored(list), closed });
      }),
    );
  });

  it('follows a moveto with implicit linetos, reads H, V, h and v, and says y points up', () => {
    expect(polygonOf(pointsFromPath('M0,0 10,0 10,10')).points).toEqual([[0, 10], [10, 10], [10, 0]]);
    const hv = polygonOf(pointsFromPath('m 10 10 h 20 v 20 l -20 0 z'));
    expect(hv.points).toEqual([[10, 30], [30, 30], [30, 10], [10, 10]]);
    expect(hv.from).toMatch(/closed.*y points up/);
  });

  it('drops the repeated start of a closed path written "L x0 y0 Z"', () => {
    expect(polygonOf(pointsFromPath('M0 0 L1 0 L1 1 L0 0 Z')).points).toHaveLength(3);
    expect(polygonOf(pointsFromPath('M0 0 L1 0 L1 1 L0 0')).points).toHaveLength(4);
  });

  it('gives Ripplet’s own coordinates back with the frame [0, 0] under its scale(1,-1)', () => {
    const flip = parseTransform('scale(1,-1)');
    if (!flip.ok) throw new Error(flip.error);
    expect(polygonOf(pointsFromPath('M0 0 L1 0 L0.5 0.6667 Z', flip.affine, [0, 0])).points).toEqual([[0, 0], [1, 0], [0.5, 0.6667]]);
  });
});

describe('pointsFromPath: curves, arcs and subpaths', () => {
  it('samples a relative arc on its circle, end points exact', () => {
    // A half circle of radius 10 about (10, 0), drawn relative; the frame [0, 0] makes y → −y.
    const path = pathOf(pointsFromPath('m 0 0 a 10 10 0 0 1 20 0', undefined, [0, 0]));
    const [sub] = path.subpaths;
    expect(sub!.curved).toBe(true);
    expect(sub!.commands).toBe('M A');
    const s = sub!.samples;
    expect(s.length / 2).toBeGreaterThan(100);
    for (let i = 0; i < s.length; i += 2) expect(Math.abs(Math.hypot(s[i]! - 10, s[i + 1]!) - 10)).toBeLessThan(1e-9);
    expect([s[s.length - 2], s[s.length - 1]]).toEqual([20, 0]);
    // Sweep 1 in SVG (y down) goes through (10, −10), which is (10, 10) with y up.
    const top = Math.max(...s.filter((_, i) => i % 2 === 1));
    expect(top).toBeCloseTo(10, 6);
  });

  it('samples a relative cubic on its Bézier: B(1/2) = (P0 + 3 P1 + 3 P2 + P3) / 8', () => {
    const path = pathOf(pointsFromPath('M 0 0 c 0 8 8 8 8 0', undefined, [0, 0]));
    const s = path.subpaths[0]!.samples;
    let best = Infinity;
    for (let i = 0; i < s.length; i += 2) best = Math.min(best, Math.hypot(s[i]! - 4, s[i + 1]! + 6));
    expect(best).toBeLessThan(1e-9);
  });

  it('keeps several subpaths to choose from, each with its closure and commands', () => {
    const path = pathOf(pointsFromPath('M0 0 L1 0 L1 1 Z M 5 5 Q 6 7 7 5 T 9 5 M 0 9 H 3'));
    expect(path.subpaths.map((sub) => [sub.closed, sub.curved, sub.commands, sub.segments])).toEqual([
      [true, false, 'M L Z', 3],
      [false, true, 'M Q T', 2],
      [false, false, 'M H', 1],
    ]);
    expect(path.chosen).toBe(0);
  });

  it('refuses malformed paths and huge ones with a message, and never throws on any text', () => {
    expect(refusal('')).toMatch(/the path is empty/);
    expect(refusal('L 0 0')).toMatch(/the path cannot be read: string should start with `M` or `m`/);
    expect(refusal('M 0 0 # 1 1')).toMatch(/the path cannot be read: bad command # \(at character 7\)/);
    expect(refusal(`M0 0${' l1 0'.repeat(MAX_SEGMENTS)}`)).toMatch(new RegExp(`${MAX_SEGMENTS + 1} segments; Ripplet reads paths of at most ${MAX_SEGMENTS}`));
    const alphabet = fc.constantFrom(...'MmLlHhVvZzCcSsQqTtAa0123456789.,-+eE '.split(''));
    fc.assert(
      fc.property(fc.oneof(fc.string({ unit: alphabet, maxLength: 80 }), fc.string({ unit: 'binary', maxLength: 80 })), (d) => {
        const result = pointsFromPath(d);
        if (!result.ok) expect(result.error.length).toBeGreaterThan(0);
        else if ('points' in result) expect(result.points.every(([x, y]) => Number.isFinite(x) && Number.isFinite(y))).toBe(true);
        else expect(result.path.subpaths.every((sub) => sub.samples.every(Number.isFinite))).toBe(true);
      }),
      { numRuns: 2000 },
    );
  });
});

describe('parseTransform', () => {
  const apply = (m: Affine, [x, y]: Point): Point => [m[0] * x + m[2] * y + m[4], m[1] * x + m[3] * y + m[5]];
  const read = (text: string): Affine => {
    const result = parseTransform(text);
    if (!result.ok) throw new Error(result.error);
    return result.affine;
  };

  it('applies a list right to left: translate(a b) scale(s) maps p to s·p + (a, b)', () => {
    fc.assert(
      fc.property(small, small, fc.integer({ min: -9, max: 9 }), small, small, (a, b, s, x, y) => {
        expect(apply(read(`translate(${a} ${b}) scale(${s})`), [x, y])).toEqual([s * x + a, s * y + b]);
      }),
    );
  });

  it('composes associatively, and rotate(θ, c) keeps c fixed', () => {
    const m = read('rotate(30)');
    const n = read('skewX(10)');
    const o = read('matrix(1 2 3 4 5 6)');
    compose(compose(m, n), o).forEach((value, i) => expect(value).toBeCloseTo(compose(m, compose(n, o))[i]!, 12));
    const fixed = apply(read('rotate(90, 3, 4)'), [3, 4]);
    expect(fixed[0]).toBeCloseTo(3, 12);
    expect(fixed[1]).toBeCloseTo(4, 12);
  });

  it('refuses what it cannot read', () => {
    expect(parseTransform('scale(1,2,3)').ok).toBe(false);
    expect(parseTransform('perspective(2)').ok).toBe(false);
    expect(parseTransform('translate(1 2) oops').ok).toBe(false);
    expect(read('')).toEqual([1, 0, 0, 1, 0, 0]);
  });
});
