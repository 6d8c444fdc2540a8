import { describe, expect, it } from 'vitest';
import { CHOICES, choiceOf, FAMILY_IDS, familyOf, makeMask, schemeKey, type Scheme } from '../../../src/schemes/index';
import { defaultDesign } from '../../../src/state/defaults';
import { formatLink, parseLink } from '../../../src/state/link/link';
import { paramValue, schemeError, withParam } from '../../../src/state/params';

const starts: Scheme[] = CHOICES.map((choice) => choice.fallback);

describe('the scheme registry', () => {
  it('registers the five families once each, in selector order', () => {
    expect(FAMILY_IDS).toEqual(['bspline', 'pitolli', 'gpp', 'fourpoint', 'custom']);
    expect(new Set(CHOICES.map((c) => c.id)).size).toBe(CHOICES.length);
  });

  it.each(starts.map((s) => [choiceOf(s), s] as const))('%s: its starting scheme is valid and owned by its entry', (id, scheme) => {
    expect(schemeError(scheme)).toBeNull();
    expect(familyOf(scheme).id).toBe(scheme.family);
    expect(id).toBe(CHOICES.find((c) => c.owns(scheme) && c.fallback.family === scheme.family)!.id);
  });

  it.each(starts.map((s) => [choiceOf(s), s] as const))('%s: round-trips through its link keys', (_id, scheme) => {
    const link = formatLink({ ...defaultDesign, scheme });
    expect(link).toContain(`family=${scheme.family}`);
    const read = parseLink(link);
    expect(read.ok && read.design.scheme).toEqual(scheme);
  });

  it.each(starts.map((s) => [choiceOf(s), s] as const))('%s: has a label, a formula and a mask that sums to M', (_id, scheme) => {
    const family = familyOf(scheme);
    expect(family.label(scheme)).toMatch(/\S/);
    expect(family.formula(scheme).general.length).toBeGreaterThan(0);
    const mask = makeMask(scheme);
    expect(mask.coefficients.reduce((a, b) => a + b, 0)).toBeCloseTo(mask.dilation, 12);
    expect(makeMask(scheme)).toBe(mask);
  });

  it.each(starts.map((s) => [choiceOf(s), s] as const))('%s: every parameter is readable, in range, and settable to its range ends', (_id, scheme) => {
    for (const spec of familyOf(scheme).params(scheme)) {
      const value = paramValue(scheme, spec.name)!;
      expect(value).toBeGreaterThanOrEqual(spec.min - 1e-12);
      expect(value).toBeLessThanOrEqual(spec.max + 1e-12);
      expect(spec.step).toBeGreaterThan(0);
      const moved = withParam(scheme, spec.name, spec.max)!;
      expect(paramValue(moved, spec.name)).toBe(spec.max);
    }
  });

  it('refuses an unknown family naming the ones it knows', () => {
    expect(() => familyOf({ family: 'hermite' })).toThrow(/bspline, pitolli, gpp, fourpoint, custom/);
  });
});

describe('makeMask(scheme): core memoises it on the canonical key', () => {
  it('gives one mask for equal schemes held in different objects, and another for a different parameter', () => {
    const a: Scheme = { family: 'pitolli', h: 0.5, N: 3, M: 2 };
    const b: Scheme = { family: 'pitolli', h: 0.5, N: 3, M: 2 };
    expect(schemeKey(a)).toBe('pitolli h=0.5 N=3 M=2');
    expect(makeMask(b)).toBe(makeMask(a));
    expect(makeMask({ ...a, h: 0.25 })).not.toBe(makeMask(a));
  });
});
