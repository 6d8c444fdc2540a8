import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bsplineMask, gppMask, pitolliMask, subdivideOnce } from '../../../src/core/index';

const randomPoints = (min: number, max: number) =>
  fc.integer({ min, max }).chain((n) =>
    fc.array(fc.double({ min: -1e3, max: 1e3, noNaN: true }), { minLength: 2 * n, maxLength: 2 * n }).map((a) => Float64Array.from(a)),
  );

function point(p: Float64Array, k: number): [number, number] {
  const n = p.length / 2;
  const i = ((k % n) + n) % n;
  return [p[2 * i]!, p[2 * i + 1]!];
}

function combination(terms: [number, [number, number]][]): [number, number] {
  return terms.reduce<[number, number]>(([x, y], [w, [px, py]]) => [x + w * px, y + w * py], [0, 0]);
}

function expectPoint(out: Float64Array, j: number, expected: [number, number]): void {
  const n = out.length / 2;
  const i = ((j % n) + n) % n;
  expect(out[2 * i]).toBeCloseTo(expected[0], 11);
  expect(out[2 * i + 1]).toBeCloseTo(expected[1], 11);
}

describe('subdivideOnce(points, mask, { closed }), one step of (20)', () => {
  it('with the Chaikin mask is the corner-cutting rule (11): 3/4 P_k + 1/4 P_(k+1) and 1/4 P_k + 3/4 P_(k+1)', () => {
    fc.assert(
      fc.property(randomPoints(2, 12), (P) => {
        const n = P.length / 2;
        const out = subdivideOnce(P, bsplineMask(2, 2), { closed: true });
        for (let k = 0; k < n; k++) {
          // Output j = 2k + 2 is the paper's P^m_(2k): the mask is indexed from a_0, so the rule appears shifted by two.
          expectPoint(out, 2 * k + 2, combination([[3 / 4, point(P, k)], [1 / 4, point(P, k + 1)]]));
          expectPoint(out, 2 * k + 3, combination([[1 / 4, point(P, k)], [3 / 4, point(P, k + 1)]]));
        }
      }),
    );
  });

  it('with the ternary mask b_{2,3} is the rule (17)', () => {
    fc.assert(
      fc.property(randomPoints(3, 12), (P) => {
        const n = P.length / 2;
        const out = subdivideOnce(P, bsplineMask(2, 3), { closed: true });
        for (let k = 0; k < n; k++) {
          expectPoint(out, 3 * k + 6, combination([[1 / 9, point(P, k)], [7 / 9, point(P, k + 1)], [1 / 9, point(P, k + 2)]]));
          expectPoint(out, 3 * k + 5, combination([[1 / 3, point(P, k)], [2 / 3, point(P, k + 1)]]));
          expectPoint(out, 3 * k + 4, combination([[2 / 3, point(P, k)], [1 / 3, point(P, k + 1)]]));
        }
      }),
    );
  });

  it('on an open polygon applies the same rule inside and only the mask’s end taps at the ends', () => {
    const P = Float64Array.from([0, 0, 4, 0, 4, 4, 0, 8]);
    const out = subdivideOnce(P, bsplineMask(2, 2), { closed: false });
    expect(Array.from(out)).toEqual([0, 0, 0, 0, 1, 0, 3, 0, 4, 1, 4, 3, 3, 5, 1, 7, 0, 6, 0, 2]);
  });

  it('maps n closed points to M·n and n open points to M(n−1)+K+1', () => {
    fc.assert(
      fc.property(
        randomPoints(1, 20),
        fc.constantFrom(bsplineMask(0, 2), bsplineMask(3, 5), pitolliMask(0.5, 4, 3), gppMask(4, 5), gppMask(6, 7, 1)),
        (P, mask) => {
          const n = P.length / 2;
          const K = mask.coefficients.length - 1;
          expect(subdivideOnce(P, mask, { closed: true }).length).toBe(2 * mask.dilation * n);
          expect(subdivideOnce(P, mask, { closed: false }).length).toBe(2 * (mask.dilation * (n - 1) + K + 1));
        },
      ),
    );
  });

  it('does not mutate its inputs', () => {
    fc.assert(
      fc.property(randomPoints(1, 15), fc.boolean(), fc.double({ min: 0, max: 1, noNaN: true }), (P, closed, h) => {
        const mask = pitolliMask(h, 3, 3);
        const before = Float64Array.from(P);
        const maskBefore = Float64Array.from(mask.coefficients);
        const out = subdivideOnce(P, mask, { closed });
        expect(out).not.toBe(P);
        expect(Array.from(P)).toEqual(Array.from(before));
        expect(Array.from(mask.coefficients)).toEqual(Array.from(maskBefore));
      }),
    );
  });

  it('preserves the centroid of a closed polygon times M (each residue class of the mask sums to 1)', () => {
    fc.assert(
      fc.property(randomPoints(2, 10), fc.double({ min: 0, max: 1, noNaN: true }), (P, h) => {
        const out = subdivideOnce(P, pitolliMask(h, 2, 3), { closed: true });
        for (const d of [0, 1]) {
          let before = 0;
          let after = 0;
          for (let i = d; i < P.length; i += 2) before += P[i]!;
          for (let i = d; i < out.length; i += 2) after += out[i]!;
          expect(after).toBeCloseTo(3 * before, 8);
        }
      }),
    );
  });
});
