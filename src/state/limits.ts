/** The caps that keep every design small enough to edit, share and draw without freezing the tab. */

/** Most control points a design may hold. */
export const MAX_POINTS = 5000;
/** Largest |coordinate| of a control point. */
export const MAX_COORDINATE = 1e6;
/** Highest explicit subdivision level. */
export const MAX_LEVEL = 12;
/** Undo steps kept. */
export const MAX_HISTORY = 200;
/** Notices kept on screen. */
export const MAX_NOTICES = 5;
/** A drawn limit curve has at most this many points. */
export const MAX_CURVE_POINTS = 2 ** 18;
/** Points dragged, moved or inserted are rounded to this grid, so that share links stay short and exact. */
export const POINT_GRID = 1e-4;
