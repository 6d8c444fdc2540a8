import { describe, expect, it } from 'vitest';
import {
  bsplineMask,
  cascadeIterate,
  gppMask,
  integerValues,
  limitPoints,
  maskInfo,
  operatorValues,
  pitolliMask,
  refinableValues,
  subdivideOnce,
  type Mask,
} from '../../../src/core/index';

/** Asserts that `run` throws a RangeError whose message matches every pattern (the parameter and its range). */
function expectRangeError(run: () => unknown, ...patterns: RegExp[]): void {
  let error: unknown;
  try {
    run();
  } catch (e) {
    error = e;
  }
  expect(error).toBeInstanceOf(RangeError);
  for (const pattern of patterns) expect((error as RangeError).message).toMatch(pattern);
}

const chaikin = bsplineMask(2, 2);
const square = Float64Array.from([0, 0, 1, 0, 1, 1, 0, 1]);

describe('mask constructors reject parameters outside their ranges', () => {
  it('pitolliMask: N < 2, M ∉ {2, 3}, non-finite h', () => {
    expectRangeError(() => pitolliMask(0.5, 1, 2), /\bN\b/, /≥ 2/);
    expectRangeError(() => pitolliMask(0.5, 2.5, 2), /\bN\b/, /integer/);
    expectRangeError(() => pitolliMask(0.5, 2, 4), /\bM\b/, /2 or 3/);
    expectRangeError(() => pitolliMask(Number.NaN, 2, 2), /\bh\b/, /finite/);
    expectRangeError(() => pitolliMask(Infinity, 3, 3), /\bh\b/, /finite/);
  });

  it('bsplineMask: N < 0, M < 2, non-integers, too much work', () => {
    expectRangeError(() => bsplineMask(-1, 2), /\bN\b/, /≥ 0/);
    expectRangeError(() => bsplineMask(2, 1), /\bM\b/, /≥ 2/);
    expectRangeError(() => bsplineMask(2, 2.5), /\bM\b/, /integer/);
    expectRangeError(() => bsplineMask(3000, 30), /N = 3000/, /2\^27/);
  });

  it('gppMask(m, h): h ≤ m − 1, m < 2, non-finite h', () => {
    expectRangeError(() => gppMask(3, 2), /\bh\b/, /greater than m − 1 = 2/);
    expectRangeError(() => gppMask(4, 3), /\bh\b/, /m − 1 = 3/);
    expectRangeError(() => gppMask(1, 3), /\bm\b/, /\[2, 1000\]/);
    expectRangeError(() => gppMask(3, Number.NaN), /\bh\b/, /finite/);
  });

  it('gppMask(m, h, l): m ≤ 3, h at or below m − 2 + log2(1 + 2^(l−1)), non-finite l', () => {
    expectRangeError(() => gppMask(3, 10, 1), /\bm\b/, /\[4, 1000\]/);
    expectRangeError(() => gppMask(5, 4, 2), /\bh\b/, /m − 2 \+ log2\(1 \+ 2\^\(l−1\)\)/);
    expectRangeError(() => gppMask(5, 7, Number.NaN), /\bl\b/, /finite/);
  });
});

describe('curves, φ and S f reject bad input', () => {
  it('limitPoints: too few points, odd length, non-finite points, a bad level', () => {
    expectRangeError(() => limitPoints(Float64Array.from([0, 0]), chaikin, 2, { closed: true }), /points/, /at least 2/);
    expectRangeError(() => limitPoints(Float64Array.from([0, 0, 1, 1]), chaikin, 2, { closed: false }), /points/, /at least 3/);
    expectRangeError(() => limitPoints(Float64Array.from([0, 0, 1]), chaikin, 2, { closed: true }), /points/, /even/);
    expectRangeError(() => limitPoints(Float64Array.from([0, 0, 1, Number.NaN]), chaikin, 2, { closed: true }), /points/, /finite/);
    expectRangeError(() => limitPoints(square, chaikin, -1, { closed: true }), /level/, /≥ 0/);
    expectRangeError(() => limitPoints(square, chaikin, 1.5, { closed: true }), /level/, /integer/);
  });

  it('subdivide: an odd or empty point array', () => {
    expectRangeError(() => subdivideOnce(new Float64Array(0), chaikin, { closed: true }), /points/, /at least 1/);
    expectRangeError(() => subdivideOnce(Float64Array.from([1, 2, 3]), chaikin, { closed: false }), /points/);
  });

  it('every evaluator refuses output over the cap of 2^22 values, quickly', () => {
    const start = performance.now();
    expectRangeError(() => limitPoints(square, chaikin, 30, { closed: true }), /cap/, /2\^22/);
    expectRangeError(() => limitPoints(square, chaikin, 5000, { closed: false }), /cap/, /2\^22/);
    expectRangeError(() => refinableValues(pitolliMask(0.5, 2, 3), 40), /refinableValues/, /2\^22/);
    expectRangeError(() => cascadeIterate(chaikin, 25), /cascadeIterate/, /2\^22/);
    expectRangeError(() => operatorValues(Math.sin, chaikin, 30, [0, 10]), /operatorValues/, /2\^22/);
    expectRangeError(() => operatorValues(Math.sin, chaikin, 2, [-1e12, 1e12]), /operatorValues/, /2\^22/);
    expectRangeError(() => operatorValues(Math.sin, chaikin, 1e9, [0, 1]), /2\^22/);
    expect(performance.now() - start).toBeLessThan(1000);
  });

  it('operatorValues: a ≥ b, non-finite ends, f(ξ_k) not finite', () => {
    expectRangeError(() => operatorValues(Math.sin, chaikin, 3, [2, 2]), /a < b/);
    expectRangeError(() => operatorValues(Math.sin, chaikin, 3, [3, 1]), /a < b/, /a = 3, b = 1/);
    expectRangeError(() => operatorValues(Math.sin, chaikin, 3, [Number.NaN, 1]), /\ba\b/, /finite/);
    expectRangeError(() => operatorValues(Math.sin, chaikin, 3, [0, Infinity]), /\bb\b/, /finite/);
    expectRangeError(() => operatorValues((x) => (x > 1 ? Number.NaN : x), chaikin, 3, [0, 2]), /ξ_k/, /finite/);
    expectRangeError(() => operatorValues(Math.log, chaikin, 3, [-3, 0]), /ξ_k/);
  });

  it('maskInfo, integerValues and operatorValues: malformed masks', () => {
    const bad = (coefficients: number[], dilation: number): Mask => ({ coefficients: Float64Array.from(coefficients), dilation });
    expectRangeError(() => maskInfo(bad([0.5, 1, 0.5], 1)), /dilation/, /\[2, 64\]/);
    expectRangeError(() => maskInfo(bad([0.5, Number.NaN, 0.5], 2)), /coefficients/, /finite/);
    expectRangeError(() => maskInfo(bad([1], 2)), /coefficients/, /at least 2/);
    // A length that is not 1 + a multiple of M − 1 is a mask like any other: support [0, 3/2]; here the sum rule fails.
    expect(maskInfo(bad([1, 1, 1, 1], 3))).toMatchObject({ support: [0, 1.5], supportLength: 2, sumRule: false, converges: false, phaseSums: [2, 1, 1] });
    expectRangeError(() => integerValues(bad([0.5, 0.5, 0.25, 0.5], 2)), /sum rule/);
    expectRangeError(() => operatorValues(Math.sin, bad([1, 1.5], 2.5), 2, [0, 1]), /dilation/);
  });
});
