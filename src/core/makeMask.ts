import type { Mask } from './types';

/** Masks kept: a slider dragged back and forth comes back to the same few values (its steps are fixed). */
const CAPACITY = 64;
const masks = new Map<string, Mask>();

/**
 * The mask named by `key`, built by `build` the first time and then kept (the CAPACITY most recently used), so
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
  if (masks.size > CAPACITY) masks.delete(masks.keys().next().value!);
  return mask;
}
