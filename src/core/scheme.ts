import { bsplineMask } from './masks/bspline';
import { customMask } from './masks/custom';
import { gppMask } from './masks/gpp';
import { pitolliMask } from './masks/pitolli';
import type { Mask, MaskSource } from './types';

const FAMILIES = ['bspline', 'pitolli', 'gpp', 'custom'] as const;

/** The mask that a scheme description names: { family: 'bspline' | 'pitolli' | 'gpp' | 'custom', …its parameters }. */
export function makeMask(source: MaskSource): Mask {
  if (typeof source !== 'object' || source === null) throw new RangeError(`scheme must be an object { family, … }, got ${String(source)}.`);
  switch (source.family) {
    case 'bspline':
      return bsplineMask(source.N, source.M);
    case 'pitolli':
      return pitolliMask(source.h, source.N, source.M);
    case 'gpp':
      return gppMask(source.m, source.h, source.l);
    case 'custom':
      return { ...customMask(source.a, source.M), source };
    default:
      throw new RangeError(`scheme.family must be one of ${FAMILIES.join(', ')}, got ${String((source as { family: unknown }).family)}.`);
  }
}
