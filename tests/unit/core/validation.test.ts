import { describe, expect, it } from 'vitest';
import { bsplineMask, cascadeIterate, customMask, gppMask, limitPoints, maskInfo, minimumPoints, operatorValues, pitolliMask, refinableValues, subdivide, subdivideOnce, type Mask } from '../../../src/core/index';
import { makeMask, type Scheme } from '../../../src/schemes/index';

/** Runs `call` and returns the RangeError it throws (failing otherwise), checking it came within a second. */
function rangeError(call: () => unknown, ...patterns: RegExp[]): RangeError {
  const start = performance.now();
  let error: unknown;
  try {
    call();
  } catch (e) {
    error = e;
  }
  expect(performance.now() - start).toBeLessThan(1000);
  expect(error).toBeInstanceOf(RangeError);
  for (const pattern of patterns) expect((error as Error).message).toMatch(pattern);
  return error as RangeError;
}

const hand = (a: number[], dilation: number): Mask => ({ coefficients: Float64Array.from(a), dilation });
const zeroDilation = hand([1, 1], 0);
const square = Float64Array.of(0, 0, 1, 0, 1, 1, 0, 1);
const chaikin = bsplineMask(2, 2);

describe('issue 12: calls that hung, returned garbage or were wrong', () => {
  it('a dilation of 0 gets a RangeError naming mask.dilation from φ, the cascade, subdivide and limitPoints, open or closed', () => {
    rangeError(() => refinableValues(zeroDilation, 2), /mask\.dilation/, /\[2, 64\]/);
    rangeError(() => cascadeIterate(zeroDilation, 2), /mask\.dilation/);
    for (const closed of [false, true]) {
      rangeError(() => subdivideOnce(square, zeroDilation, { closed }), /mask\.dilation/);
      rangeError(() => limitPoints(square, zeroDilation, 2, { closed }), /mask\.dilation/);
      rangeError(() => subdivide(square, zeroDilation, { closed }), /mask\.dilation/);
    }
  });

  it('subdivide is subdivideOnce, the name the issue used', () => {
    expect(subdivide).toBe(subdivideOnce);
    expect(subdivide(square, chaikin, { closed: true })).toEqual(subdivideOnce(square, chaikin, { closed: true }));
  });

  it('subdivide refuses NaN or ∞ coordinates, a dilation of 1 or 2.5, a NaN coefficient and a single coefficient', () => {
    for (const bad of [Number.NaN, Infinity, -Infinity]) {
      rangeError(() => subdivideOnce(Float64Array.of(0, 0, bad, 1), chaikin, { closed: false }), /points/, /finite/);
    }
    rangeError(() => subdivideOnce(square, hand([1, 1], 1), { closed: true }), /mask\.dilation/);
    rangeError(() => subdivideOnce(square, hand([0.5, 1, 0.5], 2.5), { closed: true }), /mask\.dilation/);
    rangeError(() => subdivideOnce(square, hand([0.5, Number.NaN, 0.5], 2), { closed: true }), /mask\.coefficients/, /a_1 is NaN/);
    rangeError(() => subdivideOnce(square, hand([2], 2), { closed: true }), /mask\.coefficients/, /at least 2/);
  });

  it('makeMask({ family: "foo" }) names the families instead of returning undefined', () => {
    rangeError(() => makeMask({ family: 'foo' } as unknown as Scheme), /scheme\.family/, /bspline, pitolli, gpp/);
    rangeError(() => makeMask(null as unknown as Scheme), /scheme/);
  });

  it('limitPoints and subdivide without options take an open polygon; bad options are named', () => {
    const open = limitPoints(square, chaikin, 2, { closed: false });
    expect(limitPoints(square, chaikin, 2)).toEqual(open);
    expect(subdivideOnce(square, chaikin)).toEqual(subdivideOnce(square, chaikin, { closed: false }));
    rangeError(() => limitPoints(square, chaikin, 2, { closed: 1 } as unknown as { closed: boolean }), /options\.closed/, /true or false/);
    rangeError(() => limitPoints(square, chaikin, 2, 'closed' as unknown as { closed: boolean }), /options/);
  });

  it('gppMask(9, h, 3.3) takes an h 2e-16 above the bound m − 2 + log2(1 + 2^(l−1)) and refuses the double below', () => {
    // The bound is 9.56671231196997753…: 9.566712311969978 lies above it, 9.566712311969976 below.
    expect(gppMask(9, 9.566712311969978, 3.3).coefficients.length).toBe(11);
    rangeError(() => gppMask(9, 9.566712311969976, 3.3), /\bh\b/, /m − 2 \+ log2\(1 \+ 2\^\(l−1\)\)/);
    // l = 1: the bound is m − 1 exactly.
    rangeError(() => gppMask(5, 4, 1), /\bh\b/);
    expect(gppMask(5, 4.000000000000001, 1).coefficients.length).toBe(7);
  });

  it('pitolliMask(0.5, 3, 1) says M must be 2 or 3, without a reason about M ≥ 4', () => {
    const error = rangeError(() => pitolliMask(0.5, 3, 1), /\bM must be 2 or 3\b/, /got 1\b/);
    expect(error.message).not.toMatch(/M ≥ 4/);
    rangeError(() => pitolliMask(0.5, 3, 4), /M ≥ 4/);
  });

  it('never returns NaN or ∞ for finite input: sums that overflow are refused', () => {
    const huge = Float64Array.of(1e308, 1e308, -1e308, 1e308, 1e308, -1e308, -1e308, -1e308);
    const wild = hand([-1, 2, 2, -1], 2);
    rangeError(() => subdivideOnce(huge, wild, { closed: true }), /overflows/);
    rangeError(() => limitPoints(huge, wild, 3, { closed: true }), /overflows/);
    // Phases sum to 1, but the cascade grows like 2^50 per level, and φ at the integers is not determined: a RangeError, not NaN.
    rangeError(() => refinableValues(hand([2 ** 50, 1, 1 - 2 ** 50, 0], 2), 8), /mask/);
  });

  it('every entry point checks its mask: minimumPoints, maskInfo, operatorValues', () => {
    rangeError(() => minimumPoints(zeroDilation, true), /mask\.dilation/);
    rangeError(() => minimumPoints(chaikin, 'yes' as unknown as boolean), /closed/);
    rangeError(() => maskInfo({ coefficients: [0.5, 1, 0.5], dilation: 2 } as unknown as Mask), /mask\.coefficients/, /Float64Array/);
    rangeError(() => operatorValues('x' as unknown as (x: number) => number, chaikin, 2, [0, 1]), /\bf\b/, /function/);
    rangeError(() => operatorValues(Math.sin, chaikin, 2, [0] as unknown as [number, number]), /interval/);
    rangeError(() => refinableValues(undefined as unknown as Mask, 2), /mask/);
  });

  it('a mask too long for φ at the integers, or for the work cap, is refused at once', () => {
    rangeError(() => refinableValues(bsplineMask(600, 2), 0), /at most 512/);
    rangeError(() => limitPoints(new Float64Array(2 * 4096), bsplineMask(300, 2), 6, { closed: true }), /cap/);
  });
});

describe('customMask(coefficients, M)', () => {
  it('returns the mask for the 4-point scheme, with fractions as numbers', () => {
    const mask = customMask([-1 / 16, 0, 9 / 16, 1, 9 / 16, 0, -1 / 16], 2);
    expect(Array.from(mask.coefficients)).toEqual([-0.0625, 0, 0.5625, 1, 0.5625, 0, -0.0625]);
    expect(mask.dilation).toBe(2);
  });

  it('refuses a mask that breaks the sum rule, showing the phase sums', () => {
    const error = rangeError(() => customMask([0.5, 0.5, 0.5, 0.25], 2), /sum rule/, /a_0 \+ a_2 = 1/, /a_1 \+ a_3 = 0\.75/);
    expect(error.message).toMatch(/coefficients/);
    expect(customMask([1, 1, 1], 3).coefficients.length).toBe(3);
  });

  it('refuses fewer than two numbers, non-finite numbers, non-numbers and a bad M', () => {
    rangeError(() => customMask([2], 2), /coefficients/, /at least 2/);
    rangeError(() => customMask([1, Number.NaN], 2), /coefficients/, /a_1 is NaN/);
    rangeError(() => customMask([1, '1'] as unknown as number[], 2), /coefficients/, /a_1/);
    rangeError(() => customMask([1, 1], 1), /\bM\b/, /\[2, 64\]/);
    rangeError(() => customMask([1, 1], 2.5), /\bM\b/, /integer/);
    rangeError(() => customMask('1,1' as unknown as number[], 2), /coefficients/);
  });
});

describe('the free ends of an open curve whose φ jumps at its support ends', () => {
  it('the box starts at P_0 and ends at P_(n−1), not at their halves', () => {
    const P = Float64Array.of(2, 4, 6, 4, 6, 8);
    const curve = limitPoints(P, bsplineMask(0, 2), 1, { closed: false });
    expect(Array.from(curve.subarray(0, 2))).toEqual([2, 4]);
    expect(Array.from(curve.subarray(curve.length - 2))).toEqual([6, 8]);
  });
});
