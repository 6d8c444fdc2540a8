import { describe, expect, it } from 'vitest';
import { defaultDesign } from '../../../src/state/defaults';
import { designsEqual, validateDesign } from '../../../src/state/design';

const errorOf = (value: unknown): string => {
  const result = validateDesign(value);
  return result.ok ? 'ok' : result.error;
};

describe('validateDesign', () => {
  it('accepts the default design and returns a fresh copy', () => {
    const result = validateDesign(defaultDesign);
    expect(result.ok && result.design).toEqual(defaultDesign);
    expect(result.ok && result.design.points).not.toBe(defaultDesign.points);
  });

  it('drops an absent GPP l instead of keeping an undefined key', () => {
    const result = validateDesign({ ...defaultDesign, scheme: { family: 'gpp', m: 3, h: 4, l: undefined } });
    expect(result.ok && Object.keys(result.design.scheme)).toEqual(['family', 'm', 'h']);
  });

  it('names what is wrong and where', () => {
    expect(errorOf(null)).toBe('a design must be an object');
    expect(errorOf({ ...defaultDesign, extra: 1 })).toMatch(/^extra: unknown key 'extra' in a design/);
    expect(errorOf({ ...defaultDesign, scheme: { family: 'foo' } })).toBe("scheme.family: unknown family 'foo' (expected bspline, pitolli, gpp, fourpoint or custom)");
    expect(errorOf({ ...defaultDesign, points: [] })).toBe('points: a closed curve needs at least 2 control points (at most 5000), got 0');
    expect(errorOf({ ...defaultDesign, points: Array(5001).fill([0, 0]) })).toBe('points has 5001 points; at most 5000');
    expect(errorOf({ ...defaultDesign, points: [[0, Number.POSITIVE_INFINITY]] })).toBe('points[0][1]: y must be a finite number');
    expect(errorOf({ ...defaultDesign, points: [[-1e6 - 1, 0]] })).toBe('points[0][0]: |x| must be at most 1e6, got -1000001');
    expect(errorOf({ ...defaultDesign, level: 2.5 })).toBe("level must be 'auto' or a whole number from 0 to 12");
    expect(errorOf({ ...defaultDesign, scheme: { family: 'pitolli', h: 0.5, N: 2, M: 4 } })).toBe('scheme: M must be a whole number from 2 to 3; 4 is too large');
  });

  it('accepts the extreme allowed values', () => {
    expect(errorOf({ ...defaultDesign, points: [[1e6, -1e6], [-1e6, 1e6]], level: 12 })).toBe('ok');
  });
});

describe('designsEqual', () => {
  it('compares every field, with 0 equal to −0', () => {
    expect(designsEqual(defaultDesign, { ...defaultDesign, points: [[-0, 0], ...defaultDesign.points.slice(1)] })).toBe(true);
    expect(designsEqual(defaultDesign, { ...defaultDesign, points: defaultDesign.points.slice(1) })).toBe(false);
    expect(designsEqual(defaultDesign, { ...defaultDesign, scheme: { family: 'pitolli', h: 0.5, N: 2, M: 2 } })).toBe(false);
    expect(designsEqual(defaultDesign, { ...defaultDesign, level: 0 })).toBe(false);
  });
});
