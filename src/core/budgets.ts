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
/**
 * The animation frame after an input, ms of main-thread time from its start: the views that may wait a frame (φ
 * and the mask) are drawn in it while their last drawing still ends within FRAME_DRAW_MS, otherwise in the next
 * frame. A 60 Hz frame is 16.7 ms and its layout and paint take about as long as the drawing: on a desktop the
 * default scene draws all its views in about 4 ms, on a phone's CPU (4 × slower) the editor and the controls
 * alone take longer than FRAME_DRAW_MS.
 */
export const FRAME_DRAW_MS = 8;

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
/** Rounds of Lawson's reweighting, then trials of the Nelder–Mead polish, in the minimax fit of one cubic's two free control points. */
export const MAX_LAWSON_ROUNDS = 30;
export const MAX_MINIMAX_EVALUATIONS = 100;
/** The deepest level the DXF polyline within a tolerance is looked for at. */
export const MAX_POLYLINE_LEVELS = 24;
/** Drawn points of an imported subpath at most: enough for the eye, however densely it was sampled. */
export const MAX_IMPORTED_DRAWN = 4000;
/** Export SVG waits this long for its curve's Béziers, then writes the curve's points instead. */
export const MAX_EXPORT_FIT_MS = 20_000;

// Core's inputs: what one expression, custom mask or B-basis may be, so that no input can cost more than MAX_WORK.
/** Longest expression text the parser reads: a formula, not a program. */
export const MAX_EXPRESSION_LENGTH = 500;
/** Deepest nesting of parentheses, calls and unary operators the parser follows: its recursion stays shallow. */
export const MAX_NESTING = 40;
/** Largest support for φ at the integers: the dense (L+1)² system costs O(L³). */
export const MAX_INTEGER_SUPPORT = 512;
/**
 * Most coefficients a custom mask may have: φ at the integers solves a system of about K/(M−1) unknowns, at most
 * MAX_INTEGER_SUPPORT of them, so that M = 2 allows 513 and M ≥ 3 this many.
 */
export const MAX_CUSTOM_LENGTH = 1025;
/** Largest mask support the B-basis is built for: its Gram system grows as L², and no drawn scheme comes near. */
export const MAX_BBASIS_SUPPORT = 40;

// Files, links and storage read or kept: each is refused unread past its cap, so that a crafted one cannot hang the tab.
/** Longest link read: a full 5000-point design fits, anything longer is refused unread. */
export const MAX_HASH_LENGTH = 200_000;
/** Most h values a sweep link may list: a slider's worth of frames, each a full curve. */
export const MAX_SWEEP = 8;
/** Most origins one embed link may name: a course page and a few mirrors, not a list to hide a design in. */
export const MAX_ORIGINS = 8;
/** Largest file importJson reads: a 5000-point design with its history is far smaller. */
export const MAX_JSON_LENGTH = 64 * 2 ** 20;
/** Deepest JSON nesting accepted: the file format needs four levels, and the parse recursion stays shallow. */
export const MAX_JSON_DEPTH = 64;
/** Longest stored record (the session in localStorage) read back: about the whole storage quota of a browser. */
export const MAX_RECORD_STORED_LENGTH = 16 * 2 ** 20;
/** Longest saved-design name: it fits a list row. */
export const MAX_DESIGN_NAME_LENGTH = 80;
/** Most designs saved in the browser: a list one can scroll, and storage stays bounded. */
export const MAX_SAVED_DESIGNS = 100;
/** Longest saved-designs record read back: a hundred large designs fit. */
export const MAX_SAVED_DESIGNS_LENGTH = 32 * 2 ** 20;
/** Longest text the custom coefficients box reads: far more than MAX_CUSTOM_LENGTH coefficients take. */
export const MAX_COEFFICIENTS_TEXT = 20_000;
/** Longest stem of an exported design's file name (its scheme and parameters). */
export const MAX_SLUG_LENGTH = 60;

// Teaching views: what the analysis, cascade, comb and overlays compute and draw.
/** Widest S f interval and B-basis interval: enough for every figure, small enough to draw at once. */
export const MAX_INTERVAL_WIDTH = 200;
export const MAX_BBASIS_WIDTH = 32;
/** At most this many schemes are compared in one chart: more colours could not be told apart. */
export const MAX_COMPARED = 6;
/** Longest expression text kept; the parser itself refuses anything over MAX_EXPRESSION_LENGTH with a message. */
export const MAX_STORED_EXPRESSION = 2000;
/** Most pins kept: older ones are dropped first. */
export const MAX_PINS = 4;
/** Highest level the iteration view steps to: past it the polygons are too dense to tell apart. */
export const MAX_ITERATION_LEVEL = 6;
/** Highest level an overlay curve is computed at: its n·M^J points stay well under MAX_CURVE_POINTS. */
export const MAX_OVERLAY_LEVEL = 10;
/** Deepest cascade level shown, and the most samples the finest iterate may have. */
export const MAX_CASCADE_SHOWN_LEVEL = 8;
export const MAX_CASCADE_SHOWN_SAMPLES = 4096;
/** Most teeth of a curvature comb: more would fill the comb solid; the curve is sampled evenly down to this many. */
export const MAX_TEETH = 240;
/** Most intervals an operator-shape job reports: enough to mark every place on a chart, few enough to read. */
export const MAX_SHAPE_INTERVALS = 12;

// Drawing and controls: what one view draws or offers, whatever the data.
/** More φ samples than this are thinned for drawing: a 400-unit-wide chart cannot show them. */
export const MAX_PHI_DRAWN = 1600;
/** Most grid lines drawn along one axis, whatever the view's size. */
export const MAX_GRID_LINES = 500;
/** Rows a data table shows at most: a longer series is shown every stride-th sample, with a note that says so. */
export const MAX_TABLE_ROWS = 200;
/** Highest level the Level selector offers; 'auto' lets the app choose from the point count. */
export const MAX_LEVEL_OPTION = 10;
/** Most glide points of a sonified trace: a ramp between them is smooth, and more would not be heard. */
export const MAX_GLIDE = 240;

// Time and retries.
/** No recording runs longer: a minute of video is plenty for a slide, and memory stays bounded. */
export const MAX_RECORDING_MS = 60_000;
/** Worker failures in a row after which it is not started again; from the third, each restart waits twice as long. */
export const MAX_RESTARTS = 5;
/** A video recorder that has not started by then will not: the recording fails rather than waiting for ever. */
export const MAX_RECORDER_START_MS = 15_000;
/** GIF frames are at most this wide: a slide shows them small, and the file stays a few megabytes. */
export const MAX_GIF_WIDTH = 640;

// Caches: a slider dragged back and forth comes back to the same few values (its steps are fixed).
/** Masks makeMask keeps. */
export const MAX_CACHED_MASKS = 64;
/** Mask analyses the scheme cache keeps apart from φ, which is large: the analysis is what a new value of h costs most. */
export const MAX_CACHED_MASK_INFOS = 64;
/** Result buffers the worker keeps for reuse, and their bytes at most (a 2^18-point curve is 4 MiB). */
export const MAX_POOLED_BUFFERS = 8;
export const MAX_POOLED_BYTES = 2 ** 27;
/** The same on the page, where memory held between frames is the tab's own. */
export const MAX_PAGE_POOLED_BYTES = 2 ** 24;
/** Samples of the B-basis and operator jobs' grids: enough for a 480 px chart at two samples a pixel. */
export const MAX_JOB_GRID_POINTS = 1024;
