import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { defaultDesign } from '../../../src/state/defaults';
import { designsEqual } from '../../../src/state/design';
import { exportJson, importJson, type ComputedOutputs } from '../../../src/state/json';
import { designArb } from './arbitraries';

const computed: ComputedOutputs = {
  mask: Float64Array.from([1, 3, 6, 7, 6, 3, 1], (x) => x / 9),
  dilation: 3,
  curve: Float64Array.from([0, 0, 0.5, 1 / 3, 1, 1]),
  phi: { x: Float64Array.from([0, 0.5, 1]), y: Float64Array.from([0, 2 / 3, 0]) },
  level: 4,
};

const errorOf = (text: string): string => {
  const result = importJson(text);
  return result.ok ? 'ok' : result.error;
};

const valid = () => JSON.parse(exportJson(defaultDesign, computed)) as Record<string, unknown>;
const withField = (key: string, value: unknown) => JSON.stringify({ ...valid(), [key]: value });

describe('exportJson', () => {
  it('writes the ripplet/1 fields with every number at full precision', () => {
    const file = valid();
    expect(file).toEqual({
      format: 'ripplet/1',
      scheme: { family: 'pitolli', h: 0.5, N: 2, M: 3 },
      mask: [1 / 9, 3 / 9, 6 / 9, 7 / 9, 6 / 9, 3 / 9, 1 / 9],
      dilation: 3,
      closed: true,
      ends: 'free',
      controlPoints: [[0, 0], [1, 0], [0.5, 2 / 3], [1, 1], [0, 1]],
      level: 'auto',
      curveLevel: 4,
      curve: [[0, 0], [0.5, 1 / 3], [1, 1]],
      phi: { x: [0, 0.5, 1], y: [0, 2 / 3, 0] },
    });
    expect(exportJson(defaultDesign, computed)).toContain('[0.5, 0.6666666666666666]');
  });

  it('is pretty-printed: one control point per line', () => {
    expect(exportJson(defaultDesign, computed).split('\n')).toContain('    [1, 0],');
  });

  it('round-trips: importJson(exportJson(d)) gives d back (property)', () => {
    fc.assert(
      fc.property(designArb, (design) => {
        const result = importJson(exportJson(design, computed));
        if (!result.ok) throw new Error(result.error);
        expect(designsEqual(result.design, design)).toBe(true);
      }),
      { numRuns: 200 },
    );
  });
});

describe('exportJson says what was drawn', () => {
  const open = { ...defaultDesign, closed: false, ends: 'interpolate' as const };

  it('writes free ends and a note when interpolated ends fell back, and importJson reads the free design back', () => {
    const file = JSON.parse(exportJson(open, { ...computed, endsFallback: 'a_0 must be positive, got 0' })) as Record<string, unknown>;
    expect(file.ends).toBe('free');
    expect(file.note).toBe('Interpolated ends were asked for but are not available for this design (a_0 must be positive, got 0); the curve was drawn, and is written here, with free ends.');
    const back = importJson(JSON.stringify(file));
    expect(back.ok && back.design).toEqual({ ...open, ends: 'free' });
  });

  it('writes interpolated ends as they are when they were drawn', () => {
    const file = JSON.parse(exportJson(open, computed)) as Record<string, unknown>;
    expect(file.ends).toBe('interpolate');
    expect(file).not.toHaveProperty('note');
  });
});

describe('importJson', () => {
  it('gives a specific message for each kind of bad file', () => {
    expect(errorOf('{"format": ')).toMatch(/^the file is not JSON/);
    expect(errorOf('[1, 2]')).toBe('the file must hold a JSON object');
    expect(errorOf(withField('format', 'ripplet/2'))).toBe("format must be 'ripplet/1', got 'ripplet/2'");
    expect(errorOf(JSON.stringify({ ...valid(), format: undefined }))).toBe("format is missing (expected 'ripplet/1')");
    expect(errorOf(JSON.stringify({ ...valid(), controlPoints: undefined }))).toBe('controlPoints is missing');
    expect(errorOf(withField('closed', 'yes'))).toBe('closed must be true or false');
    expect(errorOf(withField('controlPoints', [[0, 0], [1, '2']]))).toBe('controlPoints[1][1]: y must be a number');
    expect(errorOf(withField('controlPoints', [[0, 0], [2e6, 0]]))).toBe('controlPoints[1][0]: |x| must be at most 1e6, got 2000000');
    expect(errorOf(withField('controlPoints', Array(5001).fill([0, 0])))).toBe('controlPoints has 5001 points; at most 5000');
    expect(errorOf(withField('controlPoints', [[0, 0]]))).toBe('controlPoints: a closed curve needs at least 2 control points (at most 5000), got 1');
    expect(errorOf(withField('scheme', { family: 'gpp', m: 3, h: 1 }))).toMatch(/^scheme: h must be greater than m − 1 = 2/);
    expect(errorOf(withField('extra', 1))).toBe("extra: unknown key 'extra' in the file");
    expect(errorOf(withField('curve', [[0, 0], [1]]))).toBe('curve[1]: curve points must have 2 coordinates');
    expect(errorOf(withField('phi', { x: [0, 1], y: [0] }))).toBe('phi: phi.x and phi.y must have the same length');
    expect(errorOf(exportJson(defaultDesign, computed).replace('"dilation": 3', '"dilation": 1e309'))).toBe('dilation must be a whole number');
    expect(errorOf(exportJson(defaultDesign, computed).replace('[1, 0]', '[1e309, 0]'))).toBe('controlPoints[1][0]: x must be a finite number');
  });

  it('refuses __proto__, constructor and prototype keys anywhere', () => {
    const text = exportJson(defaultDesign, computed);
    expect(errorOf(text.replace('{', '{"__proto__": {"polluted": true},'))).toBe("the file has a forbidden key '__proto__' at the top level");
    expect(errorOf(text.replace('"family"', '"constructor": 1, "family"'))).toBe("the file has a forbidden key 'constructor' at scheme");
    expect(errorOf(text.replace('"x": [', '"prototype": [], "x": ['))).toBe("the file has a forbidden key 'prototype' at phi");
    expect(errorOf(text.replace('[1, 0]', '[{"\\u005f_proto__": 1}, 0]'))).toBe("the file has a forbidden key '__proto__' at controlPoints[1][0]");
    expect(({} as Record<string, unknown>).polluted).toBeUndefined();
  });

  it('refuses outputs of more than 2^22 entries', () => {
    const text = withField('mask', []).replace('"mask":[]', `"mask":[${'0,'.repeat(2 ** 22)}0]`);
    expect(errorOf(text)).toBe(`mask has ${2 ** 22 + 1} entries; at most 2^22`);
  });

  it('refuses text over 64 MB before parsing it', () => {
    expect(errorOf(' '.repeat(64 * 2 ** 20 + 1))).toBe(`the file is ${64 * 2 ** 20 + 1} characters long; at most ${64 * 2 ** 20}`);
  });

  it('refuses nesting deeper than 64 levels', () => {
    expect(errorOf(withField('curve', JSON.parse('['.repeat(100) + ']'.repeat(100))))).toMatch(/nested more than 64 levels/);
  });
});
