import { MAX_VALUES, phiSampleCount, type Mask } from '../core/index';

/** Throws unless `value` is an integer ≥ 0, naming the parameter as the core does. */
export function checkLevel(value: number, name: string): void {
  if (!Number.isInteger(value) || value < 0) throw new RangeError(`${name} must be an integer ≥ 0, got ${String(value)}.`);
}

/**
 * The largest level j ≤ `requested` whose `valueCount(j)` fits the 2^22 cap (0 if none does: the core
 * then reports the overflow). Counts grow with j, so it searches upwards and stops after ~22 steps.
 */
export function largestLevel(requested: number, name: string, valueCount: (level: number) => number): number {
  checkLevel(requested, name);
  let level = 0;
  while (level < requested && valueCount(level + 1) <= MAX_VALUES) level++;
  return level;
}

/** Numbers that refinableValues(mask, level) produces: x and y. */
export function phiValueCount(mask: Mask, level: number): number {
  return 2 * phiSampleCount(mask, level);
}
