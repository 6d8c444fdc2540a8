/**
 * Every limit of the app in one place: what a design may hold, how far a curve is refined, how much one core
 * call may produce or cost, and what the main thread computes itself instead of the worker. A leaf: every layer
 * reads it and it imports nothing.
 */

/** Most control points a design may hold. */
export const MAX_POINTS = 5000;
/** Largest |coordinate| of a control point. */
export const MAX_COORDINATE = 1e6;
/** Highest subdivision level, explicit or 'auto'; also the highest level of the B-basis grid. */
export const MAX_LEVEL = 12;
/** Undo steps kept. */
export const MAX_HISTORY = 200;
/** Notices kept on screen. */
export const MAX_NOTICES = 5;
/** A drawn limit curve has at most this many points (the planner lowers the level to stay under it). */
export const MAX_CURVE_POINTS = 2 ** 18;
/** Most level polygons a frame draws: past this they are too dense to tell apart. */
export const MAX_SHOWN_LEVELS = 6;
/** Points dragged, moved or inserted are rounded to this grid, so that share links stay short and exact. */
export const POINT_GRID = 1e-4;

/** No core call may produce more than this many numbers: it would freeze the tab. */
export const MAX_VALUES = 2 ** 22;
/** Most schemes one sweep job may hold (four pins and an eight-value sweep): each is a full curve, φ and mask. */
export const MAX_SWEEP_SCHEMES = 12;
/** Highest cascade level a cascade job computes; MAX_CASCADE_VALUES may lower it further. */
export const MAX_CASCADE_LEVEL = 12;
/** Values (x and y) the iterates of one cascade job may hold together. */
export const MAX_CASCADE_VALUES = 2 ** 20;

/** No core call may take more than about this many multiply-adds: a second of work, so that no input can hang the tab. */
export const MAX_WORK = 2 ** 27;

/**
 * The main thread's budget for computing a frame itself, in the animation frame that draws it. A frame of at
 * most SYNC_ALWAYS_VALUES numbers (curve, level polygons and φ together) is always computed there. A larger one
 * is computed there when it makes at most SYNC_VALUES numbers and the recent compute rate says it takes at most
 * SYNC_MS. Anything else goes to the worker. The default scene and the 400-point stress scene make about 10^4
 * numbers, in under a millisecond once the kernels are compiled.
 */
export const SYNC_VALUES = 2 ** 17;
export const SYNC_MS = 4;
/**
 * Even at ten times the warm rate (a cold kernel, a busy machine) this many numbers cost a few milliseconds,
 * while the worker's reply to a key press waits at least a frame: Chromium holds it until the next frame is out.
 */
export const SYNC_ALWAYS_VALUES = 2 ** 15;
/** Frames the compute rate is the median of: one slow frame (a first run, a pre-emption) moves it not at all. */
export const RATE_SAMPLES = 5;

/*
 * Lessons (docs/lessons.md): enough for a lecture, small enough for a link. A packed lesson link is at most
 * MAX_LESSON_LINK characters (browsers and chat programs cut longer links); what it unpacks to, and a lesson file,
 * are capped before they are parsed, so that a crafted link or file (a deflate bomb) cannot hang the tab.
 */
export const MAX_LESSON_STEPS = 40;
export const MAX_LESSON_TEXT = 4000;
export const MAX_LESSON_TITLE = 120;
export const MAX_LESSON_HINTS = 5;
export const MAX_LESSON_CHECKS = 4;
export const MAX_LESSON_LINK = 16_000;
/** Most bytes of JSON a packed lesson may unpack to; decompression stops there. */
export const MAX_LESSON_UNPACKED_BYTES = 2 ** 21;
/** Largest lesson file Import lesson reads. */
export const MAX_LESSON_FILE_BYTES = 2 ** 23;
/** Longest stem of an exported lesson's file name (its title, in lower case). */
export const MAX_LESSON_FILE_STEM = 60;

// Curves in and out: the import of SVG paths, the fit of a control polygon, the conversion to Béziers.
/** Most points a fit of a control polygon takes: its linear system has 2n unknowns, and a fitted shape rarely needs more. */
export const MAX_FIT_POINTS = 200;
/** Larger SVG files are refused before they are read: a polygon of 5000 points fits in far less. */
export const MAX_SVG_BYTES = 5 * 1024 * 1024;
/** The longest path data read, in characters, and the most commands (segments) in it. */
export const MAX_PATH_CHARS = 2_000_000;
export const MAX_SEGMENTS = 20_000;
/** The most points an imported path is sampled at, all its subpaths together. */
export const MAX_SAMPLES = 200_000;
/** The most target points a fit of a control polygon solves with, the rows of its system, and the points it is checked at. */
export const MAX_FIT_SAMPLES = 3000;
export const MAX_FIT_ROWS = 1 << 14;
export const MAX_FIT_CHECK_POINTS = 1 << 16;
/** The most points and parameter-correction rounds core's fitControlPolygon accepts. */
export const MAX_FIT_SOLVE_POINTS = 5000;
export const MAX_FIT_ITERATIONS = 100;
/** The most exact points the Bézier conversion checks its error at: a smaller tolerance is refused as too small to check. */
export const MAX_BEZIER_CHECK_POINTS = MAX_VALUES / 4;
/** The deepest level the DXF polyline within a tolerance is looked for at. */
export const MAX_POLYLINE_LEVELS = 24;
/** Drawn points of an imported subpath at most: enough for the eye, however densely it was sampled. */
export const MAX_IMPORTED_DRAWN = 4000;
/** Export SVG waits this long for its curve's Béziers, then writes the curve's points instead. */
export const MAX_EXPORT_FIT_MS = 20_000;
