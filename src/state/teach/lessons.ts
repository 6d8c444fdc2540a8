import type { Design, Scheme } from '../types';
import { DEFAULT_VIEWS, panelViewsFrom, type PanelView } from './panelViews';
import { MAX_ITERATION_LEVEL, MAX_PINS } from '../../core/budgets';
import { t } from '../../i18n/catalog';

/** The papers' three line styles; the B-spline reference they draw "thin" is a weight, not a style. */
export type LineStyle = 'solid' | 'dashed' | 'dotted';
export type LineWeight = 'normal' | 'thin';

/** One reference series to draw beside the live one: which scheme, how, and its legend text. */
export interface OverlaySpec {
  readonly scheme: Scheme;
  readonly style: LineStyle;
  readonly weight: LineWeight;
  readonly label: string;
  /** A pin's number (1, 2, …), which also picks its colour; absent for a figure's or a sweep's series. */
  readonly pin?: number;
}

/** A reference series with what the sweep job computed for it on the current polygon. */
export interface OverlaySeries extends OverlaySpec {
  readonly curve: Float64Array;
  readonly closed: boolean;
  readonly phi: { readonly x: Float64Array; readonly y: Float64Array };
  readonly mask: Float64Array;
}

/** Stepping through the subdivision levels 0 … last (Figs. 2–3). */
export interface IterationsState {
  readonly shown: boolean;
  readonly level: number;
  readonly last: number;
  readonly playing: boolean;
  /** The limit curve is hidden, so that only the polygons are seen. */
  readonly hideLimit: boolean;
  /** Only the level-k polygon is drawn; otherwise levels 0 … k, the earlier ones fainter. */
  readonly alone: boolean;
  /** The level-1 … last polygons computed for `design` (the state's own object), interleaved; empty until then. */
  readonly polygons: readonly Float64Array[];
  readonly polygonsFor: Design | null;
}

/** Figures, iterations, comparison and cascade: what the teacher is showing (not part of the design). */
export interface LessonsState {
  /** The figure of a paper now shown, by id, and which of its panels; its caption is displayed. */
  readonly figure: string | null;
  readonly part: number;
  /** The series a figure asks for (or a sweep of h derives); `computed` holds them once the job answers. */
  readonly overlays: readonly OverlaySpec[];
  /** The h values of the user's own "Sweep h", or null. */
  readonly sweep: readonly number[] | null;
  readonly computed: readonly OverlaySeries[];
  /**
   * Pinned schemes: each is drawn, like a figure's series, on the current polygon, so that a pin stays a valid
   * comparison while the points move; the computed series for pins and overlays alike are in `computed`.
   */
  readonly pins: readonly OverlaySpec[];
  readonly iterations: IterationsState;
  readonly cascade: boolean;
  /** The views this panel shows as its subject, in order (state/teach/panelViews.ts). */
  readonly views: readonly PanelView[];
  /** The design the open figure was made for (the state's own object), so that undoing past it closes the figure. */
  readonly figureDesign: Design | null;
  /** The designs (the history's own objects) each part of the open figure was shown on: Undo and Redo go back to them. */
  readonly figureParts: readonly { readonly design: Design; readonly part: number }[];
  /** A figure that Undo closed, with the design it belongs to: Redo back to that design reopens it. */
  readonly undoneFigure: { readonly figure: string; readonly part: number; readonly design: Design } | null;
}

/** Pin colours (and numbers) cycle after this many. */
export const PIN_TONES = 4;

export type LessonsAction =
  | { readonly type: 'lessons/showFigure'; readonly figure: string | null; readonly part?: number }
  | { readonly type: 'lessons/setOverlays'; readonly overlays: readonly OverlaySpec[] }
  | { readonly type: 'lessons/setSweep'; readonly sweep: readonly number[] | null }
  | { readonly type: 'lessons/overlaysComputed'; readonly series: readonly OverlaySeries[] }
  | { readonly type: 'lessons/pin'; readonly scheme: Scheme; readonly label: string }
  | { readonly type: 'lessons/unpin'; readonly pin: number }
  | { readonly type: 'lessons/clearPins' }
  | { readonly type: 'lessons/showIterations'; readonly shown: boolean; readonly last?: number }
  | { readonly type: 'lessons/setLevel'; readonly level: number }
  | { readonly type: 'lessons/stepLevel'; readonly by: 1 | -1; readonly wrap?: boolean }
  | { readonly type: 'lessons/setPlaying'; readonly playing: boolean }
  | { readonly type: 'lessons/setHideLimit'; readonly hide: boolean }
  | { readonly type: 'lessons/setAlone'; readonly alone: boolean }
  | { readonly type: 'lessons/polygonsComputed'; readonly design: Design; readonly polygons: readonly Float64Array[] }
  | { readonly type: 'lessons/showCascade'; readonly shown: boolean }
  | { readonly type: 'lessons/showViews'; readonly views: readonly string[] };

export const initialLessons: LessonsState = {
  figure: null,
  part: 0,
  overlays: [],
  sweep: null,
  computed: [],
  pins: [],
  iterations: { shown: false, level: 0, last: 3, playing: false, hideLimit: false, alone: false, polygons: [], polygonsFor: null },
  cascade: false,
  views: DEFAULT_VIEWS,
  figureDesign: null,
  figureParts: [],
  undoneFigure: null,
};

const clampLevel = (level: number, last: number): number => Math.min(last, Math.max(0, Math.round(level)));

function withIterations(state: LessonsState, next: IterationsState): LessonsState {
  const { iterations: now } = state;
  const same = now.shown === next.shown && now.level === next.level && now.last === next.last && now.playing === next.playing
    && now.hideLimit === next.hideLimit && now.alone === next.alone && now.polygons === next.polygons && now.polygonsFor === next.polygonsFor;
  return same ? state : { ...state, iterations: next };
}

function stepLevel(iterations: IterationsState, by: 1 | -1, wrap: boolean): IterationsState {
  const { level, last } = iterations;
  const next = level + by;
  if (next > last) return wrap ? { ...iterations, level: 0 } : { ...iterations, playing: false };
  return { ...iterations, shown: true, level: Math.max(0, next) };
}

/** The next pin: numbered one past the newest, dashed, labelled "Pin 2: …". */
function pinSpec(pins: readonly OverlaySpec[], scheme: Scheme, label: string): OverlaySpec {
  const pin = (pins[pins.length - 1]?.pin ?? 0) + 1;
  return { scheme, style: 'dashed', weight: 'normal', label: t('change.pin', { pin: String(pin), label }), pin };
}

/** The pin's colour among PIN_TONES (1 … PIN_TONES). */
export function pinTone(pin: number): number {
  return ((pin - 1) % PIN_TONES) + 1;
}

/** The lessons slice after one action; levels are kept in 0 … last, and last in 1 … MAX_ITERATION_LEVEL. */
export function reduceLessons(state: LessonsState, action: LessonsAction): LessonsState {
  switch (action.type) {
    case 'lessons/showFigure': {
      const part = action.figure === null ? 0 : Math.max(0, Math.floor(action.part ?? 0));
      return action.figure === state.figure && part === state.part ? state : { ...state, figure: action.figure, part };
    }
    case 'lessons/setOverlays':
      // The same overlays again (a figure reopened) keep what was computed for them.
      if (JSON.stringify(action.overlays) === JSON.stringify(state.overlays)) return state;
      return { ...state, overlays: action.overlays, computed: [] };
    case 'lessons/setSweep':
      return action.sweep === null && state.sweep === null ? state : { ...state, sweep: action.sweep };
    case 'lessons/overlaysComputed':
      return { ...state, computed: action.series };
    case 'lessons/pin':
      return { ...state, pins: [...state.pins, pinSpec(state.pins, action.scheme, action.label)].slice(-MAX_PINS) };
    case 'lessons/unpin':
      return state.pins.some((p) => p.pin === action.pin) ? { ...state, pins: state.pins.filter((p) => p.pin !== action.pin) } : state;
    case 'lessons/clearPins':
      return state.pins.length === 0 ? state : { ...state, pins: [] };
    case 'lessons/showIterations': {
      const last = action.last === undefined ? state.iterations.last : Math.min(MAX_ITERATION_LEVEL, Math.max(1, Math.round(action.last)));
      const level = clampLevel(state.iterations.level, last);
      return withIterations(state, { ...state.iterations, shown: action.shown, level, last, playing: action.shown && state.iterations.playing });
    }
    case 'lessons/setLevel':
      if (!Number.isFinite(action.level)) return state;
      return withIterations(state, { ...state.iterations, shown: true, level: clampLevel(action.level, state.iterations.last) });
    case 'lessons/stepLevel':
      return withIterations(state, stepLevel(state.iterations, action.by, action.wrap ?? false));
    case 'lessons/setPlaying':
      return withIterations(state, { ...state.iterations, shown: state.iterations.shown || action.playing, playing: action.playing });
    case 'lessons/setHideLimit':
      return withIterations(state, { ...state.iterations, hideLimit: action.hide === true });
    case 'lessons/setAlone':
      return withIterations(state, { ...state.iterations, alone: action.alone === true });
    case 'lessons/polygonsComputed':
      return withIterations(state, { ...state.iterations, polygons: action.polygons, polygonsFor: action.design });
    case 'lessons/showCascade':
      return action.shown === state.cascade ? state : { ...state, cascade: action.shown };
    case 'lessons/showViews': {
      const views = panelViewsFrom(Array.isArray(action.views) ? action.views : []);
      return views.join() === state.views.join() ? state : { ...state, views };
    }
  }
}
