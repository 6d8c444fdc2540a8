import { describe, expect, it } from 'vitest';
import { maskInfo } from '../../../src/core/index';
import { fourpointScheme, makeMask, familyOf } from '../../../src/schemes/index';
import { defaultDesign } from '../../../src/state/defaults';
import { formatLink, parseLink } from '../../../src/state/link/link';

// Dyn, Gregory and Levin (1987) proved C¹ for 0 < w < (√5 − 1)/8 ≈ 0.1545; Hechler, Mößner and Reif (2009)
// extended it to 0 < w < 0.1927. Outside (0, 0.1927) the limit is continuous but not C¹ (for |w| small enough).
const info = (w: number) => maskInfo(makeMask(fourpointScheme(w)));

describe('the four-point scheme', () => {
  it('has the mask (−w, 0, 1/2 + w, 1, 1/2 + w, 0, −w) with dilation 2', () => {
    const w = 1 / 16;
    expect(Array.from(makeMask(fourpointScheme(w)).coefficients)).toEqual([-w, 0, 0.5 + w, 1, 0.5 + w, 0, -w]);
    expect(makeMask(fourpointScheme(w)).dilation).toBe(2);
  });

  it.each([1 / 32, 1 / 16, 1 / 10])('is proven C¹ and not C² for w = %s, inside the known range', (w) => {
    const { smoothness, smoothnessExact, test } = info(w);
    expect(smoothness).toBe(1);
    expect(smoothnessExact).toBe(true);
    expect(test).toMatch(/^φ is C¹/);
  });

  it.each([0.2, -1 / 32])('is proven C⁰ but not C¹ for w = %s, outside the known range', (w) => {
    const { continuity, smoothness, smoothnessExact, test } = info(w);
    expect(continuity).toBe('continuous');
    expect(smoothness).toBe(0);
    expect(smoothnessExact).toBe(true);
    expect(test).toMatch(/not C¹/);
  });

  it('offers w on a slider from −1/16 to 1/4 whose steps hit the values above', () => {
    const [spec] = familyOf(fourpointScheme(1 / 16)).params(fourpointScheme(1 / 16));
    expect(spec).toMatchObject({ name: 'w', min: -1 / 16, max: 1 / 4 });
    for (const w of [-1 / 32, 1 / 32, 1 / 16, 1 / 10, 0.2]) {
      const steps = (w - spec!.min) / spec!.step;
      expect(Math.abs(steps - Math.round(steps))).toBeLessThan(1e-9);
    }
  });

  it('writes its link as family=fourpoint&w=… and reads it back', () => {
    const design = { ...defaultDesign, scheme: fourpointScheme(0.1) };
    const link = formatLink(design);
    expect(link).toMatch(/family=fourpoint&w=0\.1(&|$)/);
    const read = parseLink(link);
    expect(read.ok && read.design.scheme).toEqual({ family: 'fourpoint', w: 0.1 });
    expect(parseLink('#family=fourpoint&w=0.0625').ok).toBe(true);
  });

  it('refuses a tension outside the slider range with a message naming w', () => {
    const read = parseLink('#family=fourpoint&w=0.5');
    expect(read.ok).toBe(false);
    expect(!read.ok && read.error).toMatch(/\bw\b/);
  });
});
