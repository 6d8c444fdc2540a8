import { curveLayout, shiftCurve } from '../core/index';
import type { AppState, Design } from '../state/types';
import type { FrameResult } from '../worker/protocol';

/** A frame drawn ahead of the worker, and the newest request whose inputs it shows. */
export interface Prediction {
  readonly frame: FrameResult;
  readonly newestId: number;
}

/**
 * Draws a drag in the animation frame of its pointer move: it remembers the design of every request, and when
 * the state differs from the newest frame's design by one moved point it shifts that frame's curve (shiftCurve).
 */
export interface FramePredictor {
  /** Request `id` was sent for `design`. */
  requested(id: number, design: Design): void;
  /** The worker's frame with its curve moved to the state's design, or null when only the worker can tell. */
  predict(frame: FrameResult | null, state: AppState): Prediction | null;
}

/** Requests remembered at most: a worker that stops answering must not make the map grow. */
const REMEMBERED = 64;

export function createFramePredictor(): FramePredictor {
  const designs = new Map<number, Design>();
  let newestId = 0;
  let last: { frame: FrameResult; design: Design; newestId: number; prediction: Prediction | null } | null = null;
  return {
    requested(id, design) {
      designs.set(id, design);
      newestId = id;
      if (designs.size > REMEMBERED) designs.delete(designs.keys().next().value!);
    },
    predict(frame, state) {
      if (frame === null || state.showLevels || frame.levels.length > 0) return null;
      for (const id of designs.keys()) if (id < frame.id) designs.delete(id);
      // A render with nothing new (a zoom, a notice) draws the same prediction, so views see the same frame.
      if (last?.frame === frame && last.design === state.design && last.newestId === newestId) return last.prediction;
      const prediction = predictFrom(frame, designs.get(frame.id), newestId, state.design);
      last = { frame, design: state.design, newestId, prediction };
      return prediction;
    },
  };
}

function predictFrom(frame: FrameResult, from: Design | undefined, newestId: number, design: Design): Prediction | null {
  // The state may be ahead of the newest request (a drag sends none while it can be predicted): it is drawn all the same.
  if (from === undefined) return null;
  const index = movedPoint(from, design);
  if (index === null || index === -1) return null;
  const [x0, y0] = from.points[index]!;
  const [x1, y1] = design.points[index]!;
  const mask = { coefficients: frame.mask, dilation: frame.dilation };
  // Interpolated open ends use another basis (the blending B-basis): shiftCurve declines them.
  const layout = curveLayout(design.points.length, mask, frame.level, design.closed, design.ends);
  const curve = shiftCurve(frame.curve, layout, { index, dx: x1 - x0, dy: y1 - y0, phi: frame.phi, phiLevel: frame.phiLevel });
  return curve === null ? null : { frame: { ...frame, curve }, newestId };
}

/**
 * The one control point in which `to` differs from `from`: −1 when none does, null when the scheme, the
 * shape, the level or the number of points changed, or more than one point moved.
 */
export function movedPoint(from: Design, to: Design): number | null {
  if (from === to) return -1;
  if (from.closed !== to.closed || from.ends !== to.ends || from.level !== to.level) return null;
  if (from.scheme !== to.scheme && JSON.stringify(from.scheme) !== JSON.stringify(to.scheme)) return null;
  if (from.points.length !== to.points.length) return null;
  let moved = -1;
  for (let i = 0; i < to.points.length; i++) {
    const a = from.points[i]!;
    const b = to.points[i]!;
    if (a === b || (a[0] === b[0] && a[1] === b[1])) continue;
    if (moved !== -1) return null;
    moved = i;
  }
  return moved;
}
