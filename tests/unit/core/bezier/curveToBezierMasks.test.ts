import { describe } from 'vitest';
import { bsplineMask, customMask, gppMask, pitolliMask } from '../../../../src/core/index';
import type { Mask } from '../../../../src/core/index';
import { fitsRandomPolygons } from './bezierChecks';

// A few fixed masks with no B-spline form, beside the registry's defaults (curveToBezierRegistry.test.ts).
describe('curveToBezier, fitted, fixed masks', () => {
  const families: { name: string; mask: Mask }[] = [
    { name: 'pitolli h=0.25 N=3 M=2', mask: pitolliMask(0.25, 3, 2) },
    { name: 'pitolli h=0.75 N=3 M=3', mask: pitolliMask(0.75, 3, 3) },
    { name: 'gpp', mask: gppMask(2, 1.5) },
    { name: 'bspline N=4', mask: bsplineMask(4, 2) },
    { name: 'custom four-point', mask: customMask([-1 / 16, 0, 9 / 16, 1, 9 / 16, 0, -1 / 16], 2) },
  ];
  for (const { name, mask } of families) fitsRandomPolygons(name, mask);
});
