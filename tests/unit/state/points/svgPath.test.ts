import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { parseSvgPath, polygonFromSvg, type Affine } from '../../../../src/state/points/svgPath';
import { compose, parseTransform } from '../../../../src/state/points/svgTransform';
import type { Point } from '../../../../src/state/types';

const small = fc.integer({ min: -1000, max: 1000 });
const vertices = fc.array(fc.tuple(small, small), { minLength: 2, maxLength: 30 });

const parsed = (d: string) => {
  const result = parseSvgPath(d);
  if (!result.ok) throw new Error(result.error);
  return result;
};
const refusal = (d: string): string => {
  const result = parseSvgPath(d);
  if (result.ok) throw new Error(`accepted ${d}`);
  return result.error;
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

describe('parseSvgPath', () => {
  it('gives the vertices of absolute and relative M/L paths, closed by Z', () => {
    fc.assert(
      fc.property(vertices, fc.boolean(), (list, closed) => {
        const absolute = `M${list.map(([x, y]) => `${x} ${y}`).join(' L')}${closed ? 'Z' : ''}`;
        expect(parsed(absolute)).toEqual({ ok: true, points: list, closed });
        expect(parsed(`${relative(list)}${closed ? 'z' : ''}`)).toEqual({ ok: true, points: list, closed });
      }),
    );
  });

  it('follows a moveto with implicit linetos, and reads H, V, h and v', () => {
    expect(parsed('M0,0 10,0 10,10').points).toEqual([[0, 0], [10, 0], [10, 10]]);
    expect(parsed('m 1 1 2 0 0 2 z').points).toEqual([[1, 1], [3, 1], [3, 3]]);
    expect(parsed('M0 0H10V5h-3v2H0Z')).toEqual({ ok: true, points: [[0, 0], [10, 0], [10, 5], [7, 5], [7, 7], [0, 7]], closed: true });
  });

  it('reads compact numbers: signs and dots as separators, exponents', () => {
    expect(parsed('M-1-2L.5.5L1e1,2E-1').points).toEqual([[-1, -2], [0.5, 0.5], [10, 0.2]]);
  });

  it('drops the repeated start of a closed path written "L x0 y0 Z"', () => {
    expect(parsed('M0 0 L1 0 L1 1 L0 0 Z').points).toEqual([[0, 0], [1, 0], [1, 1]]);
    expect(parsed('M0 0 L1 0 L1 1 L0 0').points).toHaveLength(4);
  });

  it('refuses curves, naming the command and where it is', () => {
    for (const letter of ['C', 'c', 'S', 's', 'Q', 'q', 'T', 't', 'A', 'a']) {
      expect(refusal(`M0 0 L1 1 ${letter} 1 2 3 4 5 6`)).toMatch(new RegExp(`^the path has a curve \\(${letter}, .* at character 11\\); only straight segments`));
    }
  });

  it('refuses malformed paths with a specific message', () => {
    expect(refusal('')).toMatch(/^the path is empty/);
    expect(refusal('L 0 0')).toBe('a path must start with M (move to)');
    expect(refusal('M 0 0 L 1')).toBe('L at character 7 needs pairs of numbers');
    expect(refusal('M 0 0 L')).toBe('L at character 7 has no coordinates');
    expect(refusal('M 0 0 # 1 1')).toBe("unexpected '#' at character 7");
    expect(refusal('M 0 0 X 1 1')).toBe("'X' at character 7 is not an SVG path command");
    expect(refusal('M0 0 L1 0 Z M5 5 L6 6')).toMatch(/^the path has more than one subpath \(M at character 13\)/);
  });
});

describe('parseSvgPath on arbitrary text', () => {
  it('never throws: any d gives a polygon or a message', () => {
    const alphabet = fc.constantFrom(...'MmLlHhVvZzCcAa0123456789.,-+eE '.split(''));
    fc.assert(
      fc.property(fc.oneof(fc.string({ unit: alphabet, maxLength: 80 }), fc.string({ unit: 'binary', maxLength: 80 })), (d) => {
        const result = parseSvgPath(d);
        if (result.ok) expect(result.points.every(([x, y]) => Number.isFinite(x) && Number.isFinite(y))).toBe(true);
        else expect(result.error.length).toBeGreaterThan(0);
      }),
      { numRuns: 3000 },
    );
  });
});

describe('polygonFromSvg', () => {
  it('flips y, so that the polygon looks as the SVG draws it', () => {
    expect(polygonFromSvg([[1, 2], [3, -4]])).toEqual({ ok: true, points: [[1, -2], [3, 4]] });
  });

  it('undoes the scale(1,-1) group of Ripplet’s own SVG export', () => {
    const parsedTransform = parseTransform('scale(1,-1)');
    if (!parsedTransform.ok) throw new Error(parsedTransform.error);
    expect(polygonFromSvg([[0.5, 0.6667]], parsedTransform.affine)).toEqual({ ok: true, points: [[0.5, 0.6667]] });
  });

  it('refuses vertices beyond 1e6', () => {
    expect(polygonFromSvg([[0, 0], [2e6, 0]])).toMatchObject({ ok: false });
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
