import { MAX_VALUES, supportLength, type Mask } from '../core/index';
import { sequenceLength } from '../core/internal/step';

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

/** Numbers that refinableValues(mask, level) produces: x and y on L·M^level + 1 points. */
export function phiValueCount(mask: Mask, level: number): number {
  return 2 * (supportLength(mask) * mask.dilation ** level + 1);
}

/** Numbers that limitPoints(n points, mask, level) holds at once: its largest sequence, in x, y pairs. */
export function curveValueCount(n: number, mask: Mask, level: number, closed: boolean): number {
  const L = supportLength(mask);
  const grow = mask.dilation ** level;
  const count = closed ? n * grow : (n - L + 1) * grow + 1;
  return 2 * Math.max(count, sequenceLength(n, mask, level, closed));
}

/** Numbers in the level-1 … `count` control polygons together. */
export function polygonValueCount(n: number, mask: Mask, count: number, closed: boolean): number {
  let total = 0;
  for (let j = 1; j <= count; j++) total += 2 * sequenceLength(n, mask, j, closed);
  return total;
}
