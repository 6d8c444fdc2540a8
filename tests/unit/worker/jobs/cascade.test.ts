import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { cascade, isDecreasing } from '../../../../src/worker/jobs/cascade';

/** An exact rational n / d with d > 0. */
type Q = readonly [bigint, bigint];
const abs = (n: bigint): bigint => (n < 0n ? -n : n);
const toNumber = ([n, d]: Q): number => Number(n) / Number(d);

/** The cubic B-spline B₃ on [0, 4] at t = i / 2^j, exactly: 6·2^(3j)·B₃ is a polynomial in i with integer coefficients. */
function cubicBSpline(i: bigint, j: number): Q {
  const g = 2n ** BigInt(j);
  const d = 6n * g ** 3n;
  if (i <= 0n || i >= 4n * g) return [0n, 1n];
  if (i < g) return [i ** 3n, d];
  if (i < 2n * g) return [-3n * i ** 3n + 12n * i ** 2n * g - 12n * i * g ** 2n + 4n * g ** 3n, d];
  if (i < 3n * g) return [3n * i ** 3n - 24n * i ** 2n * g + 60n * i * g ** 2n - 44n * g ** 3n, d];
  return [(4n * g - i) ** 3n, d];
}

/** The impulse subdivided j times by [1, 4, 6, 4, 1] / 8, as integer numerators over 8^j: c_i = Σ_k a_(i−2k) c_k. */
function cubicCascade(j: number): bigint[] {
  const a = [1n, 4n, 6n, 4n, 1n];
  let c = [1n];
  for (let step = 0; step < j; step++) {
    const next = new Array<bigint>(2 * (c.length - 1) + a.length).fill(0n);
    c.forEach((value, k) => a.forEach((weight, t) => (next[2 * k + t]! += weight * value)));
    c = next;
  }
  return c;
}

/** max_i |c_i / 8^j − B₃(i / 2^j)| over the exact grid i = 0 … 4·2^j, in rationals. */
function cubicError(j: number): number {
  const c = cubicCascade(j);
  const scale = 8n ** BigInt(j);
  let worst: Q = [0n, 1n];
  for (let i = 0; i <= 4 * 2 ** j; i++) {
    const [n, d] = cubicBSpline(BigInt(i), j);
    const diff: Q = [abs((c[i] ?? 0n) * d - n * scale), scale * d];
    if (diff[0] * worst[1] > worst[0] * diff[1]) worst = diff;
  }
  return toNumber(worst);
}

describe('cascade job', () => {
  it('cascade(cubic B-spline) has max errors that match |c^j − B₃| computed in exact rationals, and they fall', () => {
    const output = cascade({ scheme: { family: 'bspline', N: 3, M: 2 }, levels: 7 });
    for (let j = 1; j <= 7; j++) expect(output.errors[j - 1]).toBeCloseTo(cubicError(j), 14);
    for (let j = 1; j < 7; j++) expect(output.errors[j]!).toBeLessThan(output.errors[j - 1]!);
    expect(output.verdict).toBe('uniform');
    expect(output.discontinuous).toBe(false);
  });

  it('cascade(box h = 0, N = 2, M = 2) reports non-uniform convergence: max error 1 at every level, L¹ error halving', () => {
    const output = cascade({ scheme: { family: 'pitolli', h: 0, N: 2, M: 2 }, levels: 6 });
    // The iterate is 1 on i = 2^j − 1 … 2^(j+1) − 2, while φ is the box on [1, 2] with φ(1) = φ(2) = 1/2:
    // at x = 1 − 2^−j the iterate is 1 and φ is 0.
    expect(Array.from(output.errors)).toEqual([1, 1, 1, 1, 1, 1]);
    for (let j = 1; j <= 6; j++) expect(output.l1Errors[j - 1]).toBeCloseTo(3 / 2 ** j, 12);
    expect(output.verdict).toBe('notUniform');
    expect(output.discontinuous).toBe(true);
    const { x, y } = output.exact;
    const at = (t: number): number => y[x.indexOf(t)]!;
    expect([at(1), at(1.5), at(2), at(0.5), at(2.5)]).toEqual([0.5, 1, 0.5, 0, 0]);
  });

  it('cascade refuses levels outside 1 … 12 with a RangeError naming levels', () => {
    for (const levels of [0, 13, 1.5, Number.NaN]) {
      expect(() => cascade({ scheme: { family: 'bspline', N: 3, M: 2 }, levels })).toThrow(/levels must be/);
    }
  });

  it('isDecreasing holds for geometric decay and fails for a constant or growing sequence (property)', () => {
    fc.assert(
      fc.property(fc.double({ min: 0.01, max: 0.85, noNaN: true }), fc.double({ min: 1e-3, max: 10, noNaN: true }), fc.integer({ min: 2, max: 10 }), (ratio, start, count) => {
        const decay = Array.from({ length: count }, (_, k) => start * ratio ** k);
        expect(isDecreasing(decay)).toBe(true);
        expect(isDecreasing(decay.map(() => start))).toBe(false);
        expect(isDecreasing(decay.map((value) => start * start / value))).toBe(false);
      }),
    );
  });
});
