import type { Action, Design, Point } from '../../state/types';
import type { KeyPress } from './keyboard';

/** The keys that insert a point after the focused one. */
export const INSERT_KEYS: readonly string[] = ['Insert', 'i', 'I'];

/**
 * Where a point inserted after point `index` goes: halfway to the next point (wrapping on a closed polygon);
 * after the last point of an open one, as far beyond it as half the last edge.
 */
export function pointAfter(points: readonly Point[], index: number, closed: boolean): Point {
  const here = points[index]!;
  const last = index === points.length - 1;
  if (points.length < 2) return [here[0] + 0.1, here[1]];
  if (last && !closed) {
    const before = points[index - 1]!;
    return [here[0] + (here[0] - before[0]) / 2, here[1] + (here[1] - before[1]) / 2];
  }
  const next = points[(index + 1) % points.length]!;
  return [(here[0] + next[0]) / 2, (here[1] + next[1]) / 2];
}

/** The insertPoint action for Insert (or I) pressed on point `index`, or null for any other key. */
export function insertKeyAction(press: KeyPress, index: number, design: Design): Action | null {
  if (press.ctrlKey || press.metaKey || press.altKey || !INSERT_KEYS.includes(press.key)) return null;
  if (index < 0 || index >= design.points.length) return null;
  return { type: 'design/insertPoint', index: index + 1, point: pointAfter(design.points, index, design.closed) };
}
