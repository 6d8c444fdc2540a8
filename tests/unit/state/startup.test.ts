import { describe, expect, it } from 'vitest';
import { defaultDesign } from '../../../src/state/defaults';
import { startupDesign } from '../../../src/state/startup';
import { memoryStorage } from './arbitraries';

// The refusals of a bad share link, word for word, as the app shows them on opening it (the e2e specs badInput,
// oneValidation and customMask keep one link each, for what the page does around the notice).
const POINTS = 'pts=0,0;1,0;0.5,0.6667;1,1;0,1';
const REFUSED: readonly (readonly [what: string, hash: string, message: string])[] = [
  ['malformed', `#family=pitolli&h=%E0%A4%A&N=2&M=3&${POINTS}`, "malformed percent-encoding in 'h=%E0%A4%A'"],
  ['truncated (a key without value)', '#family=pitolli&h=0.5&N=2&M', "'M' is not key=value (truncated link?)"],
  ['truncated (half a point)', '#family=pitolli&h=0.5&N=2&M=3&closed=1&pts=0,0;1,0;0.5', 'pts: point 3 has 1 coordinate, expected x,y'],
  ['unknown family', `#family=spline&N=2&M=2&${POINTS}`, "unknown family 'spline' (expected bspline, pitolli, gpp, fourpoint or custom)"],
  ['NaN', `#family=pitolli&h=NaN&N=2&M=3&${POINTS}`, "h must be a finite number, got 'NaN'"],
  ['Infinity', '#family=pitolli&h=0.5&N=2&M=3&pts=0,0;Infinity,0;1,1;0,1;0.5,0.5', "pts: point 2: x must be a finite number, got 'Infinity'"],
  ['out-of-range h', `#family=pitolli&h=5&N=2&M=3&${POINTS}`, 'scheme: h must be a number from -0.5 to 2; 5 is too large'],
  ['out-of-range coordinate', '#family=pitolli&h=0.5&N=2&M=3&pts=0,0;2e6,0;1,1;0,1;0.5,0.5', 'pts: point 2: |x| must be at most 1e6, got 2e6'],
  ['N = 30', `#family=bspline&N=30&M=2&${POINTS}`, 'scheme: N must be a whole number from 0 to 12; 30 is too large'],
  ['level 13', `#family=pitolli&h=0.5&N=2&M=3&level=13&${POINTS}`, "level must be auto or a whole number from 0 to 12, got '13'"],
  ['l = 1e308', '#family=gpp&m=4&h=5&l=1e308', 'scheme: l must be a number from -2 to 6; 1e308 is too large'],
  ['h = m − 1', '#family=gpp&m=3&h=2', 'scheme: h must be greater than m − 1 = 2 for the GPP (m, h) mask (16), got 2'],
  ['h = 1e+0x', '#family=pitolli&h=1e+0x&N=2&M=3', "h must be a finite number, got '1e+0x'"],
];

const CUSTOM: readonly (readonly [what: string, a: string, message: RegExp])[] = [
  ['breaks the sum rule', '1/2,1/2,1/2,1/4', /sum rule.*a_0 \+ a_2 = 1, a_1 \+ a_3 = 0\.75/],
  ['has a word for a coefficient', '1/2,one,1/2', /a: a_1 = 'one'/],
  ['has a single coefficient', '2', /at least 2/],
];

describe('a share link that cannot be opened', () => {
  it.each(REFUSED)('(%s) says why, in one sentence with one full stop, and opens the default design', (_what, hash, message) => {
    const startup = startupDesign(hash, memoryStorage());
    expect(startup.design).toBe(defaultDesign);
    expect(startup.notice).toEqual({ kind: 'error', text: `The shared link was not opened: ${message}. Showing the default design instead.` });
    expect(startup.notice!.text).not.toMatch(/\.\.|Invalid (type|key)|Expected .* but received|'1e 0'/);
  });

  it.each(CUSTOM)('(a custom mask that %s) says why and opens the default design', (_what, a, message) => {
    const startup = startupDesign(`#family=custom&M=2&a=${a}&closed=1&${POINTS}`, memoryStorage());
    expect(startup.design).toBe(defaultDesign);
    expect(startup.notice?.kind).toBe('error');
    expect(startup.notice?.text).toMatch(/^The shared link was not opened: /);
    expect(startup.notice?.text).toMatch(message);
  });
});

describe('a link opened over a different last design', () => {
  it('keeps that design and says what reading the saved list set aside on the way', () => {
    const storage = memoryStorage();
    const square = { scheme: { family: 'bspline', N: 2, M: 2 }, points: [[0, 0], [3, 0], [3, 2], [0, 2]], closed: true, ends: 'free', level: 'auto' };
    storage.setItem('ripplet/autosave', JSON.stringify({ format: 'ripplet/1', design: square }));
    storage.setItem('ripplet/designs', JSON.stringify({ format: 'ripplet/1', designs: [{ name: 'Broken', design: { ...square, points: [[0, 0], ['x', 1]] } }] }));
    const startup = startupDesign(`#family=pitolli&h=0.5&N=2&M=3&closed=1&${POINTS}`, storage);
    expect(startup.fromLink).toBe(true);
    expect(startup.notice?.kind).toBe('warning');
    expect(startup.notice?.text).toContain("Saved designs → 'Autosave'");
    expect(startup.notice?.text).toContain("The saved design 'Broken' is damaged");
  });
});
