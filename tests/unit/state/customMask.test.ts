import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { bsplineMask } from '../../../src/core/index';
import { makeMask } from '../../../src/schemes/index';
import { coefficientText, formatCoefficients, parseCoefficients } from '../../../src/state/custom/coefficients';
import { CUSTOM_PRESETS } from '../../../src/state/custom/presets';
import { dragCoefficient, isSymmetricList } from '../../../src/state/custom/drag';
import { formatLink } from '../../../src/state/link/link';
import { parseDesignLink } from '../../../src/state/link/designLink';
import { exportJson, importJson } from '../../../src/state/json';
import { schemeError, schemeForChoice } from '../../../src/state/params';
import type { Design, Scheme } from '../../../src/state/types';

const FOUR_POINT = [-1, 0, 9, 16, 9, 0, -1].map((v) => v / 16);
const design = (scheme: Scheme): Design => ({ scheme, points: [[0, 0], [1, 0], [1, 1], [0, 1]], closed: true, ends: 'free', level: 'auto' });

describe('parseCoefficients(text)', () => {
  it('reads fractions, decimals, a Unicode minus and constant expressions, separated by commas, semicolons or blanks', () => {
    expect(parseCoefficients('-1/16, 0, 9/16, 1, 9/16, 0, −1/16')).toEqual({ ok: true, value: FOUR_POINT });
    expect(parseCoefficients('0.25; 0.75  0.75 ;0.25')).toEqual({ ok: true, value: [0.25, 0.75, 0.75, 0.25] });
    expect(parseCoefficients('1 3 3 1')).toEqual({ ok: true, value: [1, 3, 3, 1] });
    expect(parseCoefficients('(1+sqrt(3))/4, (3+sqrt(3))/4')).toEqual({ ok: true, value: [(1 + Math.sqrt(3)) / 4, (3 + Math.sqrt(3)) / 4] });
    expect(parseCoefficients('1e-3, 2.5E2')).toEqual({ ok: true, value: [0.001, 250] });
  });

  it('names the bad entry and what is wrong with it', () => {
    expect(parseCoefficients('1/2, 9/0')).toEqual({ ok: false, error: expect.stringMatching(/^a_1 = '9\/0': divides by zero/) });
    expect(parseCoefficients('1/2, x, 1/2')).toEqual({ ok: false, error: expect.stringMatching(/^a_1 = 'x': must be a constant/) });
    expect(parseCoefficients('1/2, 1/2 +')).toMatchObject({ ok: false, error: expect.stringMatching(/^a_1/) });
    expect(parseCoefficients('')).toMatchObject({ ok: false, error: expect.stringMatching(/enter the coefficients/) });
    expect(parseCoefficients('1e400, 1')).toMatchObject({ ok: false, error: expect.stringMatching(/a_0.*not a finite number/) });
  });

  it('formatCoefficients writes exact fractions, and reading the text back gives the same doubles', () => {
    expect(formatCoefficients(FOUR_POINT)).toBe('-1/16, 0, 9/16, 1, 9/16, 0, -1/16');
    expect(coefficientText(1 / 3)).toBe('1/3');
    expect(coefficientText(Math.SQRT2)).toBe(String(Math.SQRT2));
    fc.assert(
      fc.property(fc.array(fc.oneof(fc.double({ min: -10, max: 10, noNaN: true }), fc.integer({ min: -99, max: 99 }).chain((p) => fc.integer({ min: 1, max: 4096 }).map((q) => p / q))), { minLength: 1, maxLength: 12 }), (a) => {
        const back = parseCoefficients(formatCoefficients(a));
        expect(back.ok && back.value.map((v) => (v === 0 ? 0 : v))).toEqual(a.map((v) => (v === 0 ? 0 : v)));
      }),
    );
  });
});

describe('the custom family in the state: link, file, scheme checks, presets', () => {
  it('reads the link family=custom&M=2&a=-1/16,0,9/16,1,9/16,0,-1/16 and writes it back with the same fractions', () => {
    const read = parseDesignLink('#family=custom&M=2&a=-1/16,0,9/16,1,9/16,0,-1/16&closed=1&pts=0,0;1,0;1,1;0,1');
    expect(read.ok && read.design.scheme).toEqual({ family: 'custom', M: 2, a: FOUR_POINT });
    const written = formatLink(read.ok ? read.design : design(CUSTOM_PRESETS[0]!.scheme));
    expect(written).toContain('family=custom&M=2&a=-1/16,0,9/16,1,9/16,0,-1/16&');
    expect(parseDesignLink(written)).toEqual(read);
  });

  it('refuses a link whose mask breaks the sum rule, showing the phase sums, and one without a', () => {
    const broken = parseDesignLink('#family=custom&M=2&a=1/2,1/2,1/2,1/4');
    expect(broken).toMatchObject({ ok: false, error: expect.stringMatching(/sum rule.*a_0 \+ a_2 = 1, a_1 \+ a_3 = 0\.75/) });
    expect(parseDesignLink('#family=custom&M=2')).toMatchObject({ ok: false, error: expect.stringMatching(/\ba is missing/) });
    expect(parseDesignLink('#family=custom&M=2&a=1,1,zz')).toMatchObject({ ok: false, error: expect.stringMatching(/a: a_2 = 'zz'/) });
  });

  it('refuses, in the link and the file alike, a mask whose φ is longer than the drawing allows (M = 2: at most 513 coefficients)', () => {
    const box = (n: number, M: number) => [...Array.from({ length: M }, () => 1), ...Array.from({ length: n - M }, () => 0)];
    const link = (n: number, M: number) => `#family=custom&M=${M}&a=${box(n, M).join(',')}&closed=1&pts=0,0;1,0;1,1;0,1`;
    expect(parseDesignLink(link(513, 2)).ok).toBe(true);
    const refused = parseDesignLink(link(514, 2));
    expect(refused.ok).toBe(false);
    expect(refused.ok ? '' : refused.error).toMatch(/at most 513 numbers for M = 2.*got 514/);
    expect(parseDesignLink(link(1025, 3)).ok).toBe(true);
    const file = JSON.stringify({ format: 'ripplet/1', scheme: { family: 'custom', M: 2, a: box(600, 2) }, closed: true, ends: 'free', level: 'auto', controlPoints: [[0, 0], [1, 0], [1, 1], [0, 1]] });
    const read = importJson(file);
    expect(read.ok ? '' : read.error).toMatch(/at most 513 numbers for M = 2/);
    const typed = parseCoefficients(box(514, 2).join(','));
    expect(typed.ok).toBe(true);
    expect(schemeError({ family: 'custom', M: 2, a: box(514, 2) })).toMatch(/at most 513/);
  });

  it('round-trips a custom design through a ripplet/1 file', () => {
    const d = design(CUSTOM_PRESETS[2]!.scheme);
    const mask = makeMask(d.scheme);
    const text = exportJson(d, { mask: mask.coefficients, dilation: mask.dilation, curve: new Float64Array(0), phi: { x: new Float64Array(0), y: new Float64Array(0) }, level: 3 });
    expect(JSON.parse(text).scheme).toEqual({ family: 'custom', M: 2, a: CUSTOM_PRESETS[2]!.scheme.a });
    expect(importJson(text)).toEqual({ ok: true, design: d });
  });

  it('schemeError names the sum rule with the phase sums, and the M range', () => {
    expect(schemeError({ family: 'custom', M: 3, a: FOUR_POINT })).toMatch(/sum rule.*a_0 \+ a_3 \+ … = 0\.875, a_1 \+ a_4 = 0\.5625/);
    expect(schemeError({ family: 'custom', M: 7, a: [1, 1] })).toMatch(/M must be a whole number from 2 to 5/);
    for (const preset of CUSTOM_PRESETS) expect(schemeError(preset.scheme)).toBeNull();
  });

  it('choosing Custom mask starts from the current family’s mask; leaving it starts the family afresh', () => {
    const custom = schemeForChoice({ family: 'bspline', N: 3, M: 2 }, 'custom');
    expect(custom).toEqual({ family: 'custom', M: 2, a: Array.from(bsplineMask(3, 2).coefficients) });
    expect(schemeForChoice(custom, 'pitolli').family).toBe('pitolli');
  });
});

describe('dragCoefficient(a, M, { index, value, symmetric })', () => {
  const phaseSums = (a: number[], M: number) => Array.from({ length: M }, (_, r) => a.filter((_, j) => j % M === r).reduce((s, v) => s + v, 0));

  it('keeps every phase summing to 1, and a symmetric mask symmetric', () => {
    fc.assert(
      fc.property(fc.integer({ min: 0, max: 6 }), fc.double({ min: -2, max: 2, noNaN: true }), (k, value) => {
        const next = dragCoefficient(FOUR_POINT, 2, { index: k, value, symmetric: true });
        if (next === null) return;
        expect(next[k]).toBe(value);
        phaseSums(next, 2).forEach((s) => expect(s).toBeCloseTo(1, 12));
        next.forEach((v, j) => expect(v).toBeCloseTo(next[6 - j]!, 12));
      }),
    );
  });

  it('refuses to move a phase’s only coefficient (the box), and spreads a_3 of the 4-point scheme over a_1, a_5', () => {
    expect(dragCoefficient([1, 1], 2, { index: 0, value: 0.5, symmetric: false })).toBeNull();
    expect(dragCoefficient(FOUR_POINT, 2, { index: 3, value: 0.8, symmetric: true })).toEqual([-0.0625, 0.1, 0.5625, 0.8, 0.5625, 0.1, -0.0625].map((v, j) => (j === 1 || j === 5 ? expect.closeTo(v, 15) : v)));
  });

  it('without symmetry moves only a_k and its phase', () => {
    const next = dragCoefficient([0.25, 0.75, 0.75, 0.25], 2, { index: 0, value: 0.5, symmetric: false })!;
    expect(next).toEqual([0.5, 0.75, 0.5, 0.25]);
    expect(isSymmetricList(FOUR_POINT)).toBe(true);
    expect(isSymmetricList(next)).toBe(false);
  });
});
