import type { ShapeCheck } from '../../worker/jobs/operatorShape';
import type { Scheme } from '../types';
import type { LineStyle } from './lessons';
import { MAX_BBASIS_WIDTH, MAX_COMPARED, MAX_INTERVAL_WIDTH, MAX_STORED_EXPRESSION } from '../../core/budgets';
import { t } from '../../i18n/catalog';

/** The test functions the panel offers; paper10 is the paper's (10). */
export type Preset = 'paper10' | 'abs' | 'step' | 'sin' | 'ramp';

export interface PresetSpec {
  /** Its name in the Function mode menu and in the verdicts, in the page's language. */
  readonly label: () => string;
  readonly expression: string;
  readonly interval: readonly [number, number];
}

export const PRESETS: Readonly<Record<Preset, PresetSpec>> = {
  paper10: { label: () => t('teach.preset.paper10'), expression: 'if(abs(x) <= 3.5, (-3.5 - x)(-3.5 + x), 0)', interval: [-5, 5] },
  abs: { label: () => t('teach.preset.abs'), expression: 'abs(x)', interval: [-4, 4] },
  step: { label: () => t('teach.preset.step'), expression: 'step(x)', interval: [-4, 4] },
  sin: { label: () => t('teach.preset.sin'), expression: 'sin(x)', interval: [-6, 6] },
  ramp: { label: () => t('teach.preset.ramp'), expression: 'min(max(x / 2, -1), 1)', interval: [-5, 5] },
};

/** Extra operators drawn instead of the live scheme's: Fig. 1 (B-splines N = 2, 3, 4), Fig. 7 (h = 0.5, M = 2 vs 3). */
export interface CompareSchemes {
  readonly schemes: readonly Scheme[];
  readonly styles: readonly LineStyle[];
}

/** What Function mode found for the live scheme's S f: whether it kept the samples' monotonicity and convexity. */
export interface OperatorFinding {
  readonly scheme: Scheme;
  /** The test function in words ("the monotone ramp", "f(x) = sin(x)"). */
  readonly f: string;
  readonly monotone: ShapeCheck;
  readonly convex: ShapeCheck;
}

/** Function mode (the operator S f) and the B-basis panel. */
export interface AnalysisState {
  readonly functionMode: boolean;
  readonly expression: string;
  /** The preset the expression came from, or null once the user edits it. */
  readonly preset: Preset | null;
  readonly interval: readonly [number, number];
  /** null: S f of the live scheme alone. */
  readonly compare: CompareSchemes | null;
  readonly bbasis: { readonly on: boolean; readonly alpha: number; readonly beta: number };
  /** The newest finding for the live scheme, which the Properties panel reports; null until S f is computed. */
  readonly finding: OperatorFinding | null;
}

export type AnalysisAction =
  | { readonly type: 'analysis/setFunctionMode'; readonly on: boolean }
  | { readonly type: 'analysis/setExpression'; readonly expression: string }
  | { readonly type: 'analysis/setPreset'; readonly preset: Preset }
  | { readonly type: 'analysis/setInterval'; readonly interval: readonly [number, number] }
  | { readonly type: 'analysis/setCompareSchemes'; readonly schemes: readonly Scheme[] | null; readonly styles?: readonly LineStyle[] }
  | { readonly type: 'analysis/setBBasis'; readonly on: boolean; readonly alpha: number; readonly beta: number }
  | { readonly type: 'analysis/found'; readonly finding: OperatorFinding | null };

export const initialAnalysis: AnalysisState = {
  functionMode: false,
  expression: PRESETS.paper10.expression,
  preset: 'paper10',
  interval: PRESETS.paper10.interval,
  compare: null,
  bbasis: { on: false, alpha: 0, beta: 4 },
  finding: null,
};

const STYLE_CYCLE: readonly LineStyle[] = ['solid', 'dashed', 'dotted'];

/** What an interval's ends are called, what each must be (the test and its words), and its widest width. */
interface IntervalRule {
  readonly names: readonly [string, string];
  readonly valid: (x: number) => boolean;
  readonly kind: 'refuse.interval.number' | 'refuse.interval.integer';
  readonly maxWidth: number;
}

/** Why [lo, hi] breaks the rule, or null when it keeps it: each end valid, lo < hi, hi − lo ≤ maxWidth. */
function ruleError(lo: number, hi: number, { names: [a, b], valid, kind, maxWidth }: IntervalRule): string | null {
  if (!valid(lo)) return t('refuse.interval.kind', { name: a, kind: t(kind) });
  if (!valid(hi)) return t('refuse.interval.kind', { name: b, kind: t(kind) });
  if (!(lo < hi)) return t('refuse.interval.order', { a, b, lo: String(lo), hi: String(hi) });
  if (hi - lo > maxWidth) return t('refuse.interval.width', { a, b, max: String(maxWidth), width: String(hi - lo) });
  return null;
}

const SF_INTERVAL: IntervalRule = { names: ['a', 'b'], valid: Number.isFinite, kind: 'refuse.interval.number', maxWidth: MAX_INTERVAL_WIDTH };
const BBASIS_INTERVAL: IntervalRule = { names: ['α', 'β'], valid: Number.isSafeInteger, kind: 'refuse.interval.integer', maxWidth: MAX_BBASIS_WIDTH };

/** Why [a, b] cannot be the S f interval, or null when it can: finite, a < b, b − a ≤ MAX_INTERVAL_WIDTH. */
export function intervalError(a: number, b: number): string | null {
  return ruleError(a, b, SF_INTERVAL);
}

/** Why [α, β] cannot be the B-basis interval, or null when it can: integers, α < β, β − α ≤ MAX_BBASIS_WIDTH. */
export function bBasisIntervalError(alpha: number, beta: number): string | null {
  return ruleError(alpha, beta, BBASIS_INTERVAL);
}

/** Whether a string names a preset. */
export function isPreset(value: string): value is Preset {
  return Object.hasOwn(PRESETS, value);
}

/** The analysis slice after one action; an invalid value leaves the state as it was. */
export function reduceAnalysis(state: AnalysisState, action: AnalysisAction): AnalysisState {
  switch (action.type) {
    case 'analysis/setFunctionMode':
      return action.on === state.functionMode ? state : { ...state, functionMode: action.on };
    case 'analysis/setExpression': {
      if (typeof action.expression !== 'string' || action.expression === state.expression) return state;
      const expression = action.expression.slice(0, MAX_STORED_EXPRESSION);
      const preset = state.preset !== null && PRESETS[state.preset].expression === expression ? state.preset : null;
      return { ...state, expression, preset };
    }
    case 'analysis/setPreset': {
      if (!isPreset(action.preset)) return state;
      const { expression, interval } = PRESETS[action.preset];
      return { ...state, preset: action.preset, expression, interval };
    }
    case 'analysis/setInterval': {
      const [a, b] = action.interval;
      if (intervalError(a, b) !== null) return state;
      return a === state.interval[0] && b === state.interval[1] ? state : { ...state, interval: [a, b] };
    }
    case 'analysis/setCompareSchemes':
      return { ...state, compare: compareFrom(action.schemes, action.styles) };
    case 'analysis/found':
      return action.finding === state.finding ? state : { ...state, finding: action.finding };
    case 'analysis/setBBasis': {
      const valid = bBasisIntervalError(action.alpha, action.beta) === null;
      const bbasis = valid ? { on: action.on, alpha: action.alpha, beta: action.beta } : { ...state.bbasis, on: action.on };
      const same = bbasis.on === state.bbasis.on && bbasis.alpha === state.bbasis.alpha && bbasis.beta === state.bbasis.beta;
      return same ? state : { ...state, bbasis };
    }
  }
}

function compareFrom(schemes: readonly Scheme[] | null, styles: readonly LineStyle[] | undefined): CompareSchemes | null {
  if (schemes === null || schemes.length === 0) return null;
  const kept = schemes.slice(0, MAX_COMPARED);
  return {
    schemes: kept,
    styles: kept.map((_, i) => styles?.[i] ?? STYLE_CYCLE[i % STYLE_CYCLE.length]!),
  };
}
