import type { CurveSamples } from './curveSamples';

/** The keys that move the curve's marker, as the pieces of a KeyboardEvent it reads. */
export interface MarkerKey {
  readonly key: string;
  readonly shiftKey: boolean;
}

/** Steps per span of the parameter: an arrow moves by one of them, Shift by a whole span. */
export const MARKER_STEPS_PER_SPAN = 8;

/**
 * Where the marker goes from sample `index` (null: not placed yet, at the start) for a key on the focused curve:
 * ← and → one step of t (1/8 of a span; with Shift a whole span), Home and End the ends; a closed curve wraps round.
 * Null for any other key.
 */
export function markerStep(samples: CurveSamples, index: number | null, press: MarkerKey): number | null {
  const last = samples.count - 1;
  if (press.key === 'Home') return 0;
  if (press.key === 'End') return last;
  const direction = press.key === 'ArrowRight' ? 1 : press.key === 'ArrowLeft' ? -1 : 0;
  if (direction === 0) return null;
  if (index === null) return direction > 0 ? 0 : last;
  const stride = Math.max(1, Math.round(press.shiftKey ? samples.density : samples.density / MARKER_STEPS_PER_SPAN));
  const next = index + direction * stride;
  if (samples.closed) return ((next % samples.count) + samples.count) % samples.count;
  return Math.min(last, Math.max(0, next));
}
