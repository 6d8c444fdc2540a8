import { curveLayout, levelsValueCount, phiSampleCount, type Mask } from '../core/index';
import { MAX_SHOWN_LEVELS, SYNC_ALWAYS_VALUES, SYNC_MS, SYNC_VALUES } from '../core/budgets';
import { makeMask } from '../schemes/index';
import type { FrameParams } from '../worker/client';
import { primaryDesign, sameDrawing } from './compare/side';
import { phiLevel, resolveLevel } from './level';
import type { AppState, Design } from './types';


/** What the view tells the frame loop: how many screen pixels a data unit spans (for the 'auto' level). */
export interface FrameView {
  readonly pixelsPerUnit: number;
}

/** Where a frame is computed: in the animation frame that draws it, or by the worker. */
export type FramePlace = 'local' | 'worker';

/** What a frame is asked for: the design, the levels resolved for the view, and where to compute it. */
export interface FramePlan {
  readonly design: Design;
  readonly level: number;
  readonly phiLevel: number;
  /** Level polygons asked for (0: none). */
  readonly levels: number;
  /** Why the level is lower than the design asks, if it is. */
  readonly levelNote: string | null;
  /** Whether the level was lowered to the cap (levelNote says why). */
  readonly capped: boolean;
  readonly where: FramePlace;
}

/** The numbers a frame makes: curve and polygon points in x, y pairs, and φ in x, y. */
export function frameValues(mask: Mask, points: number, level: number, levels: number, phi: number, design: Design): number {
  const layout = curveLayout(points, mask, level, design.closed, design.ends);
  return 2 * layout.count + levelsValueCount(points, mask, levels, design.closed) + 2 * phiSampleCount(mask, phi);
}

/**
 * The budget rule (budgets.ts): a frame of at most SYNC_ALWAYS_VALUES numbers is computed locally; a larger one
 * when it makes at most SYNC_VALUES numbers and `rate` (ms per number, null before any frame) says it takes at most SYNC_MS.
 */
export function framePlace(values: number, rate: number | null): FramePlace {
  if (values <= SYNC_ALWAYS_VALUES) return 'local';
  return values <= SYNC_VALUES && (rate === null || values * rate <= SYNC_MS) ? 'local' : 'worker';
}

/**
 * The one frame planner: the frame that the state and the view call for — its level, whether the level was
 * capped and why, and whether the main thread computes it (at the recent compute `rate`, ms per number) or the
 * worker does — or null when the scheme cannot make a mask (the reducer refuses such schemes, so only a corrupt
 * state gets here). Pure: it decides, the frame loop sends, and the worker computes what it is asked.
 */
export function planFrame(state: AppState, view: FrameView, rate: number | null): FramePlan | null {
  // Side by side, the compare scheme is the second editor's: this editor's frame does not depend on it.
  const design = primaryDesign(state.design);
  let mask;
  try {
    mask = makeMask(design.scheme);
  } catch {
    return null;
  }
  const resolved = resolveLevel(design, view.pixelsPerUnit, mask);
  const levels = state.showLevels ? Math.min(resolved.level, MAX_SHOWN_LEVELS) : 0;
  const phi = phiLevel(mask);
  let values = Number.POSITIVE_INFINITY;
  try {
    values = frameValues(mask, design.points.length, resolved.level, levels, phi, design);
  } catch {
    // Too few points: the worker says what is wrong; the main thread does not try.
  }
  return {
    design,
    level: resolved.level,
    phiLevel: phi,
    levels,
    levelNote: resolved.note ?? null,
    capped: resolved.capped,
    where: framePlace(values, rate),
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
