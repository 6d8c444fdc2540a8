import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { createInputsMemo, sameNumbers, sameRefs } from '../../../../src/ui/draw/inputsMemo';

describe('createInputsMemo', () => {
  it('reports a change on the first call, none when the same references come again', () => {
    const memo = createInputsMemo();
    const scheme = { family: 'bspline' };
    expect(memo.changed([scheme, 1])).toBe(true);
    expect(memo.changed([scheme, 1])).toBe(false);
  });

  it('reports a change when any reference differs, even an equal-looking object', () => {
    const memo = createInputsMemo();
    memo.changed([{ h: 0.5 }]);
    expect(memo.changed([{ h: 0.5 }])).toBe(true);
  });

  it('compares number arrays by value: a new frame with the same mask is no change', () => {
    const memo = createInputsMemo();
    memo.changed([], [new Float64Array([0.25, 0.5, 0.25])]);
    expect(memo.changed([], [new Float64Array([0.25, 0.5, 0.25])])).toBe(false);
    expect(memo.changed([], [new Float64Array([0.25, 0.5, 0.26])])).toBe(true);
    expect(memo.changed([], [new Float64Array([0.25, 0.5, 0.26, 0])])).toBe(true);
    expect(memo.changed([], [undefined])).toBe(true);
  });

  it('reports a change after reset', () => {
    const memo = createInputsMemo();
    memo.changed([1]);
    memo.reset();
    expect(memo.changed([1])).toBe(true);
  });

  it('reports no change exactly when every input equals the previous call’s', () => {
    const value = fc.oneof(fc.integer({ min: 0, max: 3 }), fc.constant(null));
    fc.assert(
      fc.property(fc.array(value, { maxLength: 4 }), fc.array(value, { maxLength: 4 }), fc.array(fc.integer({ min: 0, max: 2 }), { maxLength: 4 }), fc.array(fc.integer({ min: 0, max: 2 }), { maxLength: 4 }), (a, b, x, y) => {
        const memo = createInputsMemo();
        memo.changed(a, [Float64Array.from(x)]);
        const same = a.length === b.length && a.every((v, i) => v === b[i]) && x.length === y.length && x.every((v, i) => v === y[i]);
        expect(memo.changed(b, [Float64Array.from(y)])).toBe(!same);
      }),
    );
  });
});

describe('sameNumbers and sameRefs', () => {
  it('treat NaN as equal to NaN and absent arrays as equal to each other only', () => {
    expect(sameNumbers([Number.NaN], [Number.NaN])).toBe(true);
    expect(sameNumbers(null, undefined)).toBe(false);
    expect(sameNumbers(null, null)).toBe(true);
    expect(sameNumbers([0], [-0])).toBe(false);
    expect(sameRefs([1, 'a'], [1, 'a'])).toBe(true);
    expect(sameRefs([1], [1, 2])).toBe(false);
  });
});
