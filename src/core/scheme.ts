import { bsplineMask } from './masks/bspline';
import { gppMask } from './masks/gpp';
import { pitolliMask } from './masks/pitolli';
import type { Mask, MaskSource } from './types';

/** The mask that a scheme description names. */
export function makeMask(source: MaskSource): Mask {
  switch (source.family) {
    case 'bspline':
      return bsplineMask(source.N, source.M);
    case 'pitolli':
      return pitolliMask(source.h, source.N, source.M);
    case 'gpp':
      return gppMask(source.m, source.h, source.l);
  }
}
