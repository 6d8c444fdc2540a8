import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { defaultDesign } from '../../../../src/state/defaults';
import { designsEqual } from '../../../../src/state/design';
import { formatLink, parseLink } from '../../../../src/state/link/link';
import { parseDesignLink } from '../../../../src/state/link/designLink';
import type { Design } from '../../../../src/state/types';
import { designArb } from '../arbitraries';
import { MAX_SWEEP } from '../../../../src/core/budgets';

const errorOf = (hash: string): string => {
  const result = parseDesignLink(hash);
  return result.ok ? 'ok' : result.error;
};

const BASE = '#family=pitolli&h=0.5&N=2&M=3';

describe('parseDesignLink', () => {
  it('reads the example link, taking defaults for ends and level', () => {
    expect(parseDesignLink('#family=pitolli&h=0.5&N=2&M=3&closed=1&pts=0,0;1,0;0.5,0.6667;1,1;0,1')).toEqual({
      ok: true,
      design: { scheme: { family: 'pitolli', h: 0.5, N: 2, M: 3 }, points: [[0, 0], [1, 0], [0.5, 0.6667], [1, 1], [0, 1]], closed: true, ends: 'free', level: 'auto' },
    });
  });

  it('takes the paper’s Π_c when pts is missing, and closed=1', () => {
    const result = parseDesignLink(BASE);
    expect(result.ok && designsEqual(result.design, defaultDesign)).toBe(true);
  });

  it('tolerates a missing #, spaces, + for space and %-encoding', () => {
    const result = parseDesignLink(' family = gpp & m = 3 & h=%34 & level=%203 & ends=interpolate & closed=0 & pts=0,0;+1,%201;2,0;3,1; ');
    expect(result).toEqual({
      ok: true,
      design: { scheme: { family: 'gpp', m: 3, h: 4 }, points: [[0, 0], [1, 1], [2, 0], [3, 1]], closed: false, ends: 'interpolate', level: 3 },
    });
  });

  it('gives a specific message for each kind of broken link', () => {
    expect(errorOf('#family=foo&N=2')).toBe("unknown family 'foo' (expected bspline, pitolli, gpp, fourpoint or custom)");
    expect(errorOf('#family=pitolli&h=NaN&N=2&M=3')).toBe("h must be a finite number, got 'NaN'");
    expect(errorOf('#family=pitolli&h=1e309&N=2&M=3')).toBe("h must be a finite number, got '1e309'");
    expect(errorOf(`${BASE}&pts=0,0;1,0;1`)).toBe('pts: point 3 has 1 coordinate, expected x,y');
    expect(errorOf(`${BASE}&pts=0,0;1,0;1,2,3`)).toBe('pts: point 3 has 3 coordinates, expected x,y');
    expect(errorOf(`${BASE}&pts=0,0;2e6,0`)).toBe('pts: point 2: |x| must be at most 1e6, got 2e6');
    expect(errorOf(`${BASE}&pts=${'0,0;'.repeat(6000)}`)).toBe('pts has 6000 points; at most 5000');
    expect(errorOf(`${BASE}&pts=0,0;1,`)).toBe('pts: point 2: y is empty (truncated link?)');
    expect(errorOf('#family=pitolli&h=0.5&N=2&M')).toBe("'M' is not key=value (truncated link?)");
    expect(errorOf('#family=pitolli&h=0.5&N=2')).toBe('M is missing');
    expect(errorOf('#family=pitolli&h=%E0%A4&N=2&M=3')).toBe("malformed percent-encoding in 'h=%E0%A4'");
    expect(errorOf(`${BASE}&h=0.7`)).toBe("duplicate key 'h'");
    expect(errorOf(`${BASE}&m=3`)).toMatch(/^unknown key 'm' for family pitolli/);
    expect(errorOf(`${BASE}&closed=yes`)).toBe("closed must be 0 or 1, got 'yes'");
    expect(errorOf(`${BASE}&ends=both`)).toBe("ends must be free or interpolate, got 'both'");
    expect(errorOf(`${BASE}&level=13`)).toBe("level must be auto or a whole number from 0 to 12, got '13'");
    expect(errorOf('#family=gpp&m=3&h=2')).toMatch(/^scheme: h must be greater than m − 1 = 2 for the GPP \(m, h\) mask \(16\), got 2/);
    expect(errorOf('#family=pitolli&h=0.5&N=20&M=3')).toBe('scheme: N must be a whole number from 2 to 12; 20 is too large');
    expect(errorOf('#')).toBe('the link is empty');
    expect(errorOf(`#${'x'.repeat(200_001)}`)).toBe('the link is 200002 characters long; at most 200000');
  });

  it('refuses 10^6 points before reading any of them', () => {
    const huge = `${BASE}&pts=${'0,0;'.repeat(1_000_000)}`;
    expect(errorOf(huge)).toMatch(/^the link is \d+ characters long; at most 200000$/);
  });

  it('reads -0 as 0', () => {
    const result = parseDesignLink(`${BASE}&pts=-0,0;1,-0`);
    expect(result.ok && Object.is(result.design.points[0]![0], 0) && Object.is(result.design.points[1]![1], 0)).toBe(true);
  });
});

describe('formatLink', () => {
  it('writes the default design in the documented order, with the exact 2/3', () => {
    expect(formatLink(defaultDesign)).toBe('#family=pitolli&h=0.5&N=2&M=3&closed=1&ends=free&level=auto&pts=0,0;1,0;0.5,0.6666666666666666;1,1;0,1');
  });

  it('writes GPP l only for the k = 4 family, and −0 as 0', () => {
    const design: Design = { ...defaultDesign, scheme: { family: 'gpp', m: 4, h: 4, l: 2 }, points: [[-0, 1]], closed: false, level: 5 };
    expect(formatLink(design)).toBe('#family=gpp&m=4&h=4&l=2&closed=0&ends=free&level=5&pts=0,1');
  });

  it('round-trips exactly: parseDesignLink(formatLink(d)) is d for every valid design (property)', () => {
    fc.assert(
      fc.property(designArb, (design) => {
        const result = parseDesignLink(formatLink(design));
        if (!result.ok) throw new Error(result.error);
        expect(designsEqual(result.design, design)).toBe(true);
        expect(formatLink(result.design)).toBe(formatLink(design));
      }),
      { numRuns: 300 },
    );
  });
});

describe('share link lessons keys', () => {
  it('parseLink(formatLink(d, { fig, sweep })) gives back d, the figure and the sweep (property)', () => {
    const figureArb = fc.option(fc.constantFrom('pitolli-1', 'pitolli-6/right', 'gpp-2'), { nil: undefined });
    const sweepArb = fc.option(fc.array(fc.double({ min: -2, max: 8, noNaN: true }), { minLength: 1, maxLength: MAX_SWEEP }), { nil: undefined });
    fc.assert(
      fc.property(designArb, figureArb, sweepArb, (design, fig, sweep) => {
        const result = parseLink(formatLink(design, { fig, sweep }));
        if (!result.ok) throw new Error(result.error);
        expect(designsEqual(result.design, design)).toBe(true);
        expect(result.extras.fig).toBe(fig);
        expect(result.extras.sweep).toEqual(sweep?.map((h) => h + 0));
      }),
      { numRuns: 200 },
    );
  });

  it('formatLink appends fig and sweep after the design keys; parseDesignLink reads such a link as its design', () => {
    const hash = formatLink(defaultDesign, { fig: 'pitolli-4', sweep: [0.25, 0.5] });
    expect(hash.endsWith('&pts=0,0;1,0;0.5,0.6666666666666666;1,1;0,1&fig=pitolli-4&sweep=0.25,0.5')).toBe(true);
    const result = parseDesignLink(hash);
    expect(result.ok && designsEqual(result.design, defaultDesign)).toBe(true);
  });

  it('gives a specific message for a malformed fig or sweep', () => {
    expect(errorOf(`${BASE}&fig=<script>`)).toBe("fig must be a figure id such as pitolli-4, got '<script>'");
    expect(errorOf(`${BASE}&sweep=0.5,x`)).toBe("sweep: value 2 must be a finite number, got 'x'");
    expect(errorOf(`${BASE}&sweep=${Array(9).fill(1).join(',')}`)).toBe('sweep lists 9 values; at most 8');
  });
});
