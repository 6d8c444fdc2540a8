import { describe, expect, it } from 'vitest';
import { maskInfo, pitolliMask, gppMask } from '../../../src/core/index';
import { shapeText } from '../../../src/ui/format/maskInfoRows';

describe('shapeText', () => {
  it('shapeText says Pitolli N = 2, M = 3 preserves shape because r = 2 and N = 2 ≥ 5 − M = 2', () => {
    const info = maskInfo(pitolliMask(0.5, 2, 3));
    expect(shapeText(info, 3, { family: 'pitolli', h: 0.5, N: 2, M: 3 })).toBe(
      'yes: r = 2 ≥ 2 factors (1 + z + z²) (N = 2 ≥ 5 − M = 2), so S f reproduces linear functions and keeps monotonicity and convexity',
    );
  });

  it('shapeText says the Fig. 7 scheme (N = 2, M = 2, h < 1) does not, because N = 2 < 5 − M = 3', () => {
    const info = maskInfo(pitolliMask(0.5, 2, 2));
    expect(shapeText(info, 2, { family: 'pitolli', h: 0.5, N: 2, M: 2 })).toBe(
      'no: only r = 1 < 2 factors (1 + z) (N = 2 < 5 − M = 3), so S f reproduces only constants and may lose monotonicity and convexity',
    );
  });

  it('shapeText calls Pitolli h = 1 the B-spline, which preserves shape even for N = 2, M = 2', () => {
    const info = maskInfo(pitolliMask(1, 2, 2));
    expect(shapeText(info, 2, { family: 'pitolli', h: 1, N: 2, M: 2 })).toMatch(/^yes: r = 3 ≥ 2 factors \(1 \+ z\) \(h = 1: the B-spline\)/);
  });

  it('shapeText without a Pitolli scheme names the condition r ≥ 2', () => {
    const info = maskInfo(gppMask(4, 4.5, 1));
    expect(shapeText(info, 2, { family: 'gpp', m: 4, h: 4.5, l: 1 })).toMatch(/^no: only r = 1 < 2 factors \(1 \+ z\) \(needs r ≥ 2; for Pitolli N ≥ 5 − M\)/);
  });
});
