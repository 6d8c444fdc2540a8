import type { Action, Point } from '../../state/types';

/** Data units an arrow key moves a point; Shift moves it ten times as far. */
export const NUDGE = 0.01;
export const NUDGE_LARGE = 0.1;

/** The parts of a KeyboardEvent the editor reads. */
export interface KeyPress {
  readonly key: string;
  readonly shiftKey: boolean;
  readonly ctrlKey: boolean;
  readonly metaKey: boolean;
  readonly altKey: boolean;
}

const DIRECTIONS: ReadonlyMap<string, Point> = new Map<string, Point>([
  ['ArrowLeft', [-1, 0]],
  ['ArrowRight', [1, 0]],
  ['ArrowUp', [0, 1]],
  ['ArrowDown', [0, -1]],
]);

/** The action a key pressed on control point `index` (now at `point`) asks for, or null if none. */
export function pointKeyAction(press: KeyPress, index: number, point: Point): Action | null {
  if (press.ctrlKey || press.metaKey || press.altKey) return null;
  if (press.key === 'Delete' || press.key === 'Backspace') return { type: 'design/deletePoint', index };
  const direction = DIRECTIONS.get(press.key);
  if (direction === undefined) return null;
  const step = press.shiftKey ? NUDGE_LARGE : NUDGE;
  return { type: 'design/movePoint', index, point: [point[0] + step * direction[0], point[1] + step * direction[1]] };
}
