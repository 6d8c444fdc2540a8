import type { Action } from './types';

/**
 * The control an action comes from, as a notice cause: an error it raises is replaced by its next error and goes
 * when the same control next succeeds (a slider's value, a point moved by any means, …).
 */
export function controlCause(action: Action): string {
  if (action.type === 'design/setParam') return `control:setParam:${action.name}`;
  return `control:${action.type}`;
}

/** The cause of an error about a point's coordinates (the x and y boxes, the Points table): a move clears it. */
export const POINT_CAUSE = controlCause({ type: 'design/movePoint', index: 0, point: [0, 0] });
