import { FRAME_DRAW_MS } from '../core/budgets';

/** What the frame loop knows of a view that may wait a frame, when it reaches it in a frame. */
export interface LateChoice {
  /** Main-thread ms since the animation frame began (its compute and the views drawn before). */
  readonly spent: number;
  /** How long the view's last drawing took; undefined if it has not been timed yet. */
  readonly cost: number | undefined;
  /** Whether the view already waited the previous frame: it waits no longer. */
  readonly waited: boolean;
}

/**
 * Whether a view that may wait a frame is drawn in this one: when it waited the last frame, when its cost is not
 * known yet, or when its last drawing time still ends within `budget` ms of the frame's start. Pure.
 */
export function drawsNow({ spent, cost, waited }: LateChoice, budget: number = FRAME_DRAW_MS): boolean {
  return waited || cost === undefined || spent + cost <= budget;
}
