import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bsplineMask, gppMask, pitolliMask, subdivideOnce, type Mask } from '../../../src/core/index';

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

/** A closed step of `mask` against a rule written out in a paper: output M·k + offset is Σ_t w_t P_(k+t), for each row. */
function expectRule(mask: Mask, rows: readonly (readonly [number, readonly number[]])[]): void {
  const M = mask.dilation;
  fc.assert(
    fc.property(randomPoints(M, 12), (P) => {
      const out = subdivideOnce(P, mask, { closed: true });
      for (let k = 0; k < P.length / 2; k++) {
        for (const [offset, weights] of rows) expectPoint(out, M * k + offset, combination(weights.map((w, t): [number, [number, number]] => [w, point(P, k + t)])));
      }
    }),
  );
}

describe('subdivideOnce(points, mask, { closed }), one step of (20)', () => {
  it('with the Chaikin mask is the corner-cutting rule (11): 3/4 P_k + 1/4 P_(k+1) and 1/4 P_k + 3/4 P_(k+1)', () => {
    // Output j = 2k + 2 is the paper's P^m_(2k): the mask is indexed from a_0, so the rule appears shifted by two.
    expectRule(bsplineMask(2, 2), [[2, [3 / 4, 1 / 4]], [3, [1 / 4, 3 / 4]]]);
  });

  it('with the ternary mask b_{2,3} is the rule (17)', () => {
    expectRule(bsplineMask(2, 3), [[6, [1 / 9, 7 / 9, 1 / 9]], [5, [1 / 3, 2 / 3]], [4, [2 / 3, 1 / 3]]]);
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
