import { makeMask, type Mask, type MaskSource } from '../core/index';

const masks = new WeakMap<MaskSource, Mask>();

/**
 * makeMask(scheme), made once per scheme object: the state's schemes never change, and the frame loop asks
 * for the same one several times a frame. The mask is shared, so callers must not write into it. Throws as
 * makeMask does.
 */
export function maskFor(scheme: MaskSource): Mask {
  let mask = masks.get(scheme);
  if (mask === undefined) {
    mask = makeMask(scheme);
    masks.set(scheme, mask);
  }
  return mask;
}
