import { describe, expect, it } from 'vitest';
import { maskInfo, openCurveEPI, supportLength, type Mask } from '../../../src/core/index';
import { makeMask } from '../../../src/schemes/index';
import { paramSpecs, schemeError, type ParamSpec } from '../../../src/state/params';
import type { Scheme } from '../../../src/state/types';
import { endError } from '../core/endError';

/** A few values across a slider's range: its ends and evenly spaced steps between. */
function valuesOf(spec: ParamSpec, count: number): number[] {
  if (spec.integer) return Array.from({ length: spec.max - spec.min + 1 }, (_, i) => spec.min + i);
  return Array.from({ length: count }, (_, i) => Math.round((spec.min + ((spec.max - spec.min) * i) / (count - 1)) * 100) / 100);
}

/** Every scheme the app offers, on a grid over its sliders (the ranges of paramSpecs). */
function offeredSchemes(): Scheme[] {
  const starts: Scheme[] = [
    { family: 'bspline', N: 3, M: 2 },
    { family: 'pitolli', h: 0.5, N: 2, M: 2 },
    { family: 'gpp', m: 3, h: 4 },
    { family: 'gpp', m: 5, h: 7, l: 2 },
  ];
  const out: Scheme[] = [];
  const expand = (scheme: Scheme, index: number): void => {
    const specs = paramSpecs(scheme);
    if (index === specs.length) {
      if (schemeError(scheme) === null) out.push(scheme);
      return;
    }
    const spec = specs[index]!;
    for (const value of valuesOf(spec, 5)) {
      const next = { ...scheme, [spec.name]: value } as Scheme;
      // A later slider's range may depend on this one (GPP h on m and l): read the specs again.
      const h = paramSpecs(next).find((s) => s.name === 'h');
      expand(h && spec.name !== 'h' && 'h' in next && next.h < h.min ? ({ ...next, h: h.min } as Scheme) : next, index + 1);
    }
  };
  for (const scheme of starts) expand(scheme, 0);
  return out;
}

const polygon = (n: number) => Float64Array.from({ length: 2 * n }, (_, i) => 6 * Math.cos(1.3 * i + 0.2) + (i % 2) * 3);

describe('ends=interpolate for every scheme and parameter the app offers (issue 12)', () => {
  const schemes = offeredSchemes();

  it('covers the sliders: hundreds of schemes from all four families', () => {
    expect(schemes.length).toBeGreaterThan(300);
    expect(new Set(schemes.map((s) => s.family + ('l' in s && s.l !== undefined ? '-l' : ''))).size).toBe(4);
  });

  it('ends within 1e-12 of the coordinates, or is refused as the box or for want of proven total positivity', () => {
    let drawn = 0;
    for (const scheme of schemes) {
      const mask: Mask = makeMask(scheme);
      const proven = maskInfo(mask).totalPositivity.proven;
      const L = supportLength(mask);
      for (const n of [L + 1, 2 * L + 3]) {
        const P = polygon(n);
        let curve: Float64Array;
        try {
          curve = openCurveEPI(P, mask, 2);
        } catch (error) {
          expect(error).toBeInstanceOf(RangeError);
          const message = (error as Error).message;
          // Refused only where it cannot hold: never a false "not totally positive" where a paper proves it.
          expect(message, JSON.stringify(scheme)).toMatch(proven ? /the box/ : /the box|needs a totally positive φ/);
          continue;
        }
        drawn++;
        expect(endError(P, curve), JSON.stringify(scheme)).toBeLessThanOrEqual(1e-12);
      }
    }
    expect(drawn).toBeGreaterThan(400);
  });
});
