import { makeMask } from '../schemes/index';
import type { FrameParams } from '../worker/client';
import { primaryDesign, sameDrawing } from './compare/side';
import { phiLevel, resolveLevel } from './level';
import type { AppState, Design } from './types';

/** Most level polygons a frame draws: past this they are too dense to tell apart. */
const MAX_SHOWN_LEVELS = 6;

/** What the view tells the frame loop: how many screen pixels a data unit spans (for the 'auto' level). */
export interface FrameView {
  readonly pixelsPerUnit: number;
}

/** What a frame is asked for: the design, and the levels resolved for the view. */
export interface FramePlan {
  readonly design: Design;
  readonly level: number;
  readonly phiLevel: number;
  /** Level polygons asked for (0: none). */
  readonly levels: number;
  /** Why the level is lower than the design asks, if it is. */
  readonly levelNote: string | null;
}

/**
 * The frame that the state and the view call for, or null when the scheme cannot make a mask (the reducer
 * refuses such schemes, so only a corrupt state gets here). Pure: it decides, the frame loop sends.
 */
export function frameRequestFor(state: AppState, view: FrameView): FramePlan | null {
  // Side by side, the compare scheme is the second editor's: this editor's frame does not depend on it.
  const design = primaryDesign(state.design);
  let mask;
  try {
    mask = makeMask(design.scheme);
  } catch {
    return null;
  }
  const resolved = resolveLevel(design, view.pixelsPerUnit, mask);
  return {
    design,
    level: resolved.level,
    phiLevel: phiLevel(mask),
    levels: state.showLevels ? Math.min(resolved.level, MAX_SHOWN_LEVELS) : 0,
    levelNote: resolved.note ?? null,
  };
}

/** Whether two plans ask for the same frame (a redraw with nothing new asks for none). */
export function samePlan(a: FramePlan | null | undefined, b: FramePlan | null | undefined): boolean {
  if (!a || !b) return a === b;
  return sameDrawing(a.design, b.design) && a.level === b.level && a.phiLevel === b.phiLevel && a.levels === b.levels;
}

/** The request the compute client and computeFrame take for a plan. */
export function frameParams(plan: FramePlan): FrameParams {
  const { design } = plan;
  return {
    scheme: design.scheme,
    points: Float64Array.from(design.points.flat()),
    closed: design.closed,
    ends: design.ends,
    level: plan.level,
    phiLevel: plan.phiLevel,
    levels: plan.levels,
  };
}
