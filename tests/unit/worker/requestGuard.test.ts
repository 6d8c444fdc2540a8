import { describe, expect, it } from 'vitest';
import { limitPoints } from '../../../src/core/index';
import { makeMask, type Scheme } from '../../../src/schemes/index';
import { computeFrame } from '../../../src/worker/compute';
import type { FrameRequest } from '../../../src/worker/protocol';
import { chaikin, frame, message, thrownMessage } from './computeFixtures';
import { frameRequest } from './fixtures';

describe('computeFrame computes the levels it is asked, up to the hard budget of 2^22 values', () => {
  const budget = (what: string) => new RegExp(`^${what} would make \\d+ values, more than the budget of 4194304 \\(2\\^22\\)`);

  it('computes a closed curve at the level asked while n·M^level·2 ≤ 2^22, never lower', () => {
    // A closed square (n = 4) under Chaikin: 8·2^19 = 2^22 values at level 19.
    const result = frame(computeFrame(frameRequest(1, { level: 19 })));
    expect(result.level).toBe(19);
    expect(result).not.toHaveProperty('capped');
    expect(result.curve.length).toBe(2 ** 22);
    // Level-2 points are every 2^17-th point of level 19.
    const coarse = limitPoints(frameRequest(0).points, makeMask(chaikin), 2, { closed: true });
    for (let i = 0; i < coarse.length / 2; i++) {
      expect(result.curve[2 * i * 2 ** 17]).toBeCloseTo(coarse[2 * i]!, 12);
      expect(result.curve[2 * i * 2 ** 17 + 1]).toBeCloseTo(coarse[2 * i + 1]!, 12);
    }
  });

  it('refuses a closed curve one level over the budget (8·2^20 > 2^22) rather than lowering it', () => {
    expect(message(computeFrame(frameRequest(1, { level: 20 })))).toMatch(budget('level 20'));
    expect(message(computeFrame(frameRequest(1, { level: 40 })))).toMatch(budget('level 40'));
  });

  it('measures an open curve by its longest sequence: 2·(6·2^j − 2) ≤ 2^22 for four points under Chaikin holds at j = 18, not 19', () => {
    const result = frame(computeFrame(frameRequest(1, { closed: false, level: 18 })));
    expect(result.level).toBe(18);
    expect(result.curve.length).toBe(2 * (2 * 2 ** 18 + 1));
    expect(message(computeFrame(frameRequest(1, { closed: false, level: 19 })))).toMatch(budget('level 19'));
  });

  it('refuses a ternary curve over the budget: 8·3^11 ≤ 2^22 < 8·3^12', () => {
    const ternary = { family: 'bspline', N: 2, M: 3 } as const;
    expect(frame(computeFrame(frameRequest(1, { scheme: ternary, level: 11 }))).level).toBe(11);
    expect(message(computeFrame(frameRequest(1, { scheme: ternary, level: 12 })))).toMatch(budget('level 12'));
  });

  it('computes φ at the level asked while 2·(3·2^p + 1) ≤ 2^22 (p = 19), and refuses p = 20', () => {
    expect(frame(computeFrame(frameRequest(1, { phiLevel: 19 }))).phi.x.length).toBe(3 * 2 ** 19 + 1);
    expect(message(computeFrame(frameRequest(1, { phiLevel: 20 })))).toMatch(budget('phiLevel 20'));
  });

  it('returns every level polygon asked for, even past the curve level', () => {
    const result = frame(computeFrame(frameRequest(1, { level: 1, levels: 3 })));
    expect(result.levels.map((polygon) => polygon.length)).toEqual([16, 32, 64]);
  });
});

describe('computeFrame on bad input', () => {
  const mask = makeMask(chaikin);
  const cases: [string, Partial<FrameRequest>, () => unknown][] = [
    ['too few points for an open curve', { closed: false, points: new Float64Array([0, 0, 1, 1]) }, () =>
      limitPoints(new Float64Array([0, 0, 1, 1]), mask, 0, { closed: false })],
    ['too few points for a closed curve', { points: new Float64Array([0, 0]) }, () =>
      limitPoints(new Float64Array([0, 0]), mask, 0, { closed: true })],
    ['an odd number of coordinates', { points: new Float64Array([0, 0, 1, 1, 2]) }, () =>
      limitPoints(new Float64Array([0, 0, 1, 1, 2]), mask, 0, { closed: true })],
    ['a coordinate that is not finite', { points: new Float64Array([0, 0, 1, NaN, 2, 2]), levels: 2 }, () =>
      limitPoints(new Float64Array([0, 0, 1, NaN, 2, 2]), mask, 0, { closed: true })],
    ['a negative level', { level: -1 }, () => limitPoints(frameRequest(0).points, mask, -1, { closed: true })],
    ['a fractional level', { level: 1.5 }, () => limitPoints(frameRequest(0).points, mask, 1.5, { closed: true })],
    ['a Pitolli mask with M = 4', { scheme: { family: 'pitolli', h: 0.5, N: 3, M: 4 } }, () =>
      makeMask({ family: 'pitolli', h: 0.5, N: 3, M: 4 })],
    ['a GPP mask with h ≤ m − 1', { scheme: { family: 'gpp', m: 3, h: 2 } }, () => makeMask({ family: 'gpp', m: 3, h: 2 })],
  ];

  for (const [name, overrides, core] of cases) {
    it(`returns an ErrorResult with the core's message for ${name}`, () => {
      const response = computeFrame(frameRequest(9, overrides));
      expect(response.id).toBe(9);
      expect(message(response)).toBe(thrownMessage(core));
    });
  }

  it('names levels and phiLevel when they are not integers ≥ 0', () => {
    expect(message(computeFrame(frameRequest(1, { levels: -2 })))).toMatch(/^levels must be an integer ≥ 0/);
    expect(message(computeFrame(frameRequest(1, { phiLevel: 0.5 })))).toMatch(/^phiLevel must be an integer ≥ 0/);
  });

  it('names the family when the scheme has none it knows', () => {
    const scheme = { family: 'hermite' } as unknown as Scheme;
    expect(message(computeFrame(frameRequest(1, { scheme })))).toMatch(/^scheme\.family must be one of bspline, pitolli, gpp, fourpoint, custom, got hermite/);
  });
});

