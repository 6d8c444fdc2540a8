import type { Mask } from './types';
import { MAX_CACHED_MASKS } from './budgets';

const masks = new Map<string, Mask>();

/**
 * The mask named by `key`, built by `build` the first time and then kept (the MAX_CACHED_MASKS most recently used), so
 * that a frame, its planner and the views that ask for the same scheme share one mask. `key` must name every
 * parameter the mask depends on (the scheme registry's canonical key does); the mask is shared, so callers must
 * not write into it. A `build` that throws caches nothing.
 */
export function makeMask(key: string, build: () => Mask): Mask {
  let mask = masks.get(key);
  if (mask === undefined) {
    mask = build();
  } else {
    masks.delete(key);
  }
  masks.set(key, mask);
  if (masks.size > MAX_CACHED_MASKS) masks.delete(masks.keys().next().value!);
  return mask;
}
