import type { Point } from '../../state/types';

/** Screen pixels an arrow moves a line end; Shift ten times as far. */
export const LINE_NUDGE_PX = 4;

/** The data step an arrow key asks of a line end at zoom k (pixels per unit), or null for any other key. */
export function lineKeyStep(press: { key: string; shiftKey: boolean; ctrlKey: boolean; metaKey: boolean; altKey: boolean }, k: number): Point | null {
  if (press.ctrlKey || press.metaKey || press.altKey) return null;
  const direction: Point | undefined = ({ ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, 1], ArrowDown: [0, -1] } as Record<string, Point>)[press.key];
  if (direction === undefined) return null;
  const step = (press.shiftKey ? 10 * LINE_NUDGE_PX : LINE_NUDGE_PX) / k;
  return [direction[0] * step, direction[1] * step];
}
