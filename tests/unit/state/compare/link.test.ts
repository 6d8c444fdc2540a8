import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { minimumPoints } from '../../../../src/core/index';
import { makeMask } from '../../../../src/schemes/index';
import { readCompare, writeCompare } from '../../../../src/state/compare/link';
import { CUSTOM_PRESETS } from '../../../../src/state/custom/presets';
import { defaultDesign, PI_C } from '../../../../src/state/defaults';
import { designsEqual, schemesEqual } from '../../../../src/state/design';
import { formatLink, parseLink } from '../../../../src/state/link/link';
import { parseDesignLink } from '../../../../src/state/link/designLink';
import { exportJson, importJson, type ComputedOutputs } from '../../../../src/state/json';
import type { Design, Scheme } from '../../../../src/state/types';
import { designArb, schemeArb } from '../arbitraries';

const BASE = '#family=pitolli&h=0.5&N=2&M=2';
const errorOf = (text: string): string => {
  const read = readCompare(text);
  return read.ok ? 'ok' : read.error;
};

/** Designs side by side: any design, and a compare scheme that can draw its points. */
const comparedArb: fc.Arbitrary<Design> = fc
  .tuple(designArb, schemeArb)
  .filter(([design, compare]) => design.points.length >= minimumPoints(makeMask(compare), design.closed))
  .map(([design, compare]) => ({ ...design, compare }));

/** Malformed compare values, each with the message that says what is wrong with it. */
const MALFORMED: readonly (readonly [string, string])[] = [
  ['', 'compare: it is empty (expected e.g. compare=family:bspline,N:3,M:2)'],
  ['bspline', "compare: 'bspline' is not key:value (expected e.g. compare=family:bspline,N:3,M:2)"],
  ['N:3,M:2', 'compare: family is missing (expected e.g. compare=family:bspline,N:3,M:2)'],
  ['family:spline,N:3', "compare: unknown family 'spline' (expected bspline, pitolli, gpp, fourpoint or custom)"],
  ['family:bspline,N:3,M:2,h:0.5', "compare: unknown key 'h' for family bspline (expected N, M)"],
  ['family:bspline,N:3', 'compare: M is missing'],
  ['family:bspline,N:,M:2', 'compare: N is empty (truncated link?)'],
  ['family:bspline,N:x,M:2', "compare: N must be a finite number, got 'x'"],
  ['family:bspline,N:3,N:4,M:2', "compare: duplicate key 'N'"],
  ['family:bspline,N:3,M:2,', "compare: '' is not key:value (expected e.g. compare=family:bspline,N:3,M:2)"],
  ['family:bspline,N:3,4,M:2', "compare: N must be a finite number, got '3,4'"],
  ['family:pitolli,h:0.5,N:2,M:4', 'compare: M must be a whole number from 2 to 3; 4 is too large'],
  [':3,family:bspline', "compare: ':3' has no key before ':' (expected e.g. compare=family:bspline,N:3,M:2)"],
];

describe('readCompare and writeCompare', () => {
  it('write the example form of the README', () => {
    expect(writeCompare({ family: 'bspline', N: 3, M: 2 })).toBe('family:bspline,N:3,M:2');
    expect(writeCompare({ family: 'pitolli', h: 0.25, N: 2, M: 3 })).toBe('family:pitolli,h:0.25,N:2,M:3');
    expect(writeCompare({ family: 'gpp', m: 4, h: 4.5, l: 2 })).toBe('family:gpp,m:4,h:4.5,l:2');
  });

  it('read back exactly every scheme they write, −0 as 0 (fast-check)', () => {
    fc.assert(
      fc.property(schemeArb, (scheme) => {
        const read = readCompare(writeCompare(scheme));
        expect(read.ok && schemesEqual(read.value, scheme)).toBe(true);
      }),
    );
  });

  it('read back a custom mask, its coefficients a list after a:', () => {
    for (const { scheme } of CUSTOM_PRESETS) {
      const text = writeCompare(scheme);
      expect(text).toMatch(/^family:custom,M:\d,a:[^,]+,/);
      const read = readCompare(text);
      expect(read.ok && schemesEqual(read.value, scheme)).toBe(true);
    }
  });

  it('read keys in any order, with spaces, and gpp without l', () => {
    expect(readCompare(' M:2 , N: 3 ,family:bspline')).toEqual({ ok: true, value: { family: 'bspline', N: 3, M: 2 } });
    expect(readCompare('family:gpp,m:3,h:2.5')).toEqual({ ok: true, value: { family: 'gpp', m: 3, h: 2.5 } });
  });

  it('say specifically what is wrong with a malformed value', () => {
    for (const [value, message] of MALFORMED) expect(errorOf(value), value).toBe(message);
  });
});

describe('the share link side by side', () => {
  it('writes compare right after the first scheme, in the form the README shows', () => {
    const design: Design = { ...defaultDesign, scheme: { family: 'pitolli', h: 0.5, N: 2, M: 2 }, compare: { family: 'pitolli', h: 0.5, N: 2, M: 3 } };
    expect(formatLink(design)).toBe(`${BASE}&compare=family:pitolli,h:0.5,N:2,M:3&closed=1&ends=free&level=auto&pts=0,0;1,0;0.5,0.6666666666666666;1,1;0,1`);
    expect(formatLink(defaultDesign)).not.toContain('compare');
  });

  it('reads back every design it writes, side by side or not (fast-check)', () => {
    fc.assert(
      fc.property(fc.oneof(designArb, comparedArb), (design) => {
        const read = parseDesignLink(formatLink(design));
        expect(read.ok && designsEqual(read.design, design)).toBe(true);
        expect(read.ok && read.warning).toBeFalsy();
      }),
    );
  });

  it('opens the design without its compare scheme, and says why, when compare= cannot be read', () => {
    const read = parseDesignLink(`${BASE}&compare=family:bspline,N:3`);
    expect(read.ok).toBe(true);
    if (!read.ok) return;
    expect(read.design.compare).toBeUndefined();
    expect(read.design.scheme).toEqual({ family: 'pitolli', h: 0.5, N: 2, M: 2 });
    expect(read.design.points).toEqual(PI_C);
    expect(read.warning).toBe('The link’s compare= was not applied, so the design opened in one editor: compare: M is missing.');
  });

  it('keeps the figure and sweep keys of a link whose compare= is refused', () => {
    const read = parseLink(`${BASE}&compare=nonsense&fig=pitolli-6&sweep=0.5`);
    expect(read.ok && [read.extras.fig, read.extras.sweep, read.warning?.startsWith('The link’s compare= was not applied')]).toEqual(['pitolli-6', [0.5], true]);
  });

  it('refuses a compare scheme that cannot draw the polygon, naming the count it needs', () => {
    const read = parseDesignLink(`${BASE}&compare=family:bspline,N:4,M:2&closed=0&pts=0,0;1,0;1,1`);
    expect(read.ok && read.design.compare).toBe(undefined);
    expect(read.ok && read.warning).toBe(
      'The link’s compare= was not applied, so the design opened in one editor: compare: an open curve with this scheme needs at least 5 control points (at most 5000), got 3.',
    );
  });

  it('still refuses a link whose design is broken, whatever compare= says', () => {
    expect(parseDesignLink('#family=foo&compare=family:bspline,N:3,M:2')).toEqual({ ok: false, error: "unknown family 'foo' (expected bspline, pitolli, gpp, fourpoint or custom)" });
  });
});

describe('ripplet/1 files side by side', () => {
  const outputs = (M: number): ComputedOutputs => ({
    mask: Float64Array.from([1, 3, 3, 1], (x) => x / 4),
    dilation: M,
    curve: Float64Array.from([0, 0, 1, 1]),
    phi: { x: Float64Array.from([0, 1]), y: Float64Array.from([0, 0]) },
    level: 3,
  });
  const compare: Scheme = { family: 'bspline', N: 2, M: 3 };

  it('hold the second scheme and its own outputs under compare', () => {
    const file = JSON.parse(exportJson({ ...defaultDesign, compare }, outputs(2), outputs(3))) as Record<string, unknown>;
    expect(file.compare).toEqual({
      scheme: compare,
      mask: [0.25, 0.75, 0.75, 0.25],
      dilation: 3,
      curveLevel: 3,
      curve: [[0, 0], [1, 1]],
      phi: { x: [0, 1], y: [0, 0] },
    });
    expect(file.dilation).toBe(2);
  });

  it('read back the design with its compare scheme, with or without its outputs', () => {
    for (const second of [outputs(3), null]) {
      const read = importJson(exportJson({ ...defaultDesign, compare }, outputs(2), second));
      expect(read.ok && designsEqual(read.design, { ...defaultDesign, compare })).toBe(true);
    }
    expect(JSON.parse(exportJson(defaultDesign, outputs(2), outputs(3)))).not.toHaveProperty('compare');
  });

  it('refuse a compare entry that is not a scheme, saying where', () => {
    const file = JSON.parse(exportJson({ ...defaultDesign, compare }, outputs(2))) as Record<string, unknown>;
    const errorOfFile = (value: unknown): string => {
      const read = importJson(JSON.stringify({ ...file, compare: value }));
      return read.ok ? 'ok' : read.error;
    };
    expect(errorOfFile({ scheme: { family: 'bspline', N: 2, M: 9 } })).toBe('compare: M must be a whole number from 2 to 5; 9 is too large');
    expect(errorOfFile({ scheme: compare, extra: 1 })).toBe("compare.extra: unknown key 'extra' in compare");
    expect(errorOfFile(3)).toBe('compare must be an object');
  });
});
