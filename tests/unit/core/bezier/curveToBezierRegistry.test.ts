import { describe } from 'vitest';
import { CHOICES, makeMask } from '../../../../src/schemes/index';
import { fitsRandomPolygons } from './bezierChecks';

// Every family the registry offers, at its own default (the fixed masks are in curveToBezierMasks.test.ts).
describe('curveToBezier, fitted, every family at its default', () => {
  for (const choice of CHOICES) fitsRandomPolygons(`${choice.id} (registry default)`, makeMask(choice.fallback));
});
