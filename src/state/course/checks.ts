import { t, type MessageKey } from '../../i18n/catalog';
import { quoted } from '../messages';
import type { AppState } from '../types';
import { curveConvex, lineCounts, liveInfo, phiMinimum, polygonConvex, schemeParam } from './checkInputs';
import type { CheckSpec, LessonTask } from './lesson';

/** What a check found: it holds, it does not, or it cannot tell yet (the frame or S f is being computed). */
export interface CheckOutcome {
  readonly met: boolean | null;
  /** What was found, in words: "φ is C¹", "the line crosses the curve 3 times". */
  readonly detail: string;
}

type ArgKind = 'number' | 'whole' | 'text';
type Args = Readonly<Record<string, number | string>>;

interface CheckDef {
  /** The arguments it takes, by name: all required. */
  readonly args: Readonly<Record<string, ArgKind>>;
  /** What the task asks, for the lesson editor's list and the status line. */
  readonly describe: (args: Args) => string;
  readonly test: (state: AppState, args: Args) => CheckOutcome;
}

const num = (args: Args, name: string): number => Number(args[name]);
const SUPERSCRIPTS = '⁰¹²³⁴⁵⁶⁷⁸⁹';
/** C¹, C¹²: the smoothness as the papers write it, in plain text. */
const superscript = (n: number): string => String(n).replace(/[0-9]/g, (digit) => SUPERSCRIPTS[Number(digit)]!);
const outcome = (met: boolean | null, key: MessageKey, vars: Record<string, string | number> = {}): CheckOutcome => ({ met, detail: t(key, vars) });
const computing = (): CheckOutcome => outcome(null, 'course.detail.computing');

/**
 * THE documented list of checks (README, docs/lessons.md): named predicates over the live state and what was
 * computed from it. Each is pure; a lesson names them in its tasks, with their arguments.
 */
export const CHECKS: Readonly<Record<string, CheckDef>> = {
  'curve-convex': {
    args: {},
    describe: () => t('course.check.curve-convex'),
    test(state) {
      const convex = curveConvex(state);
      if (convex === null) return computing();
      return outcome(convex, convex ? 'course.detail.curveConvex' : 'course.detail.curveNotConvex');
    },
  },
  'polygon-convex': {
    args: {},
    describe: () => t('course.check.polygon-convex'),
    test: (state) => (polygonConvex(state) ? outcome(true, 'course.detail.polygonConvex') : outcome(false, 'course.detail.polygonNotConvex')),
  },
  'phi-nonnegative': {
    args: {},
    describe: () => t('course.check.phi-nonnegative'),
    test(state) {
      const min = phiMinimum(state);
      if (min === null) return computing();
      return min >= -1e-9 ? outcome(true, 'course.detail.phiNonnegative') : outcome(false, 'course.detail.phiNegative', { min: Number(min.toPrecision(3)) });
    },
  },
  'phi-smooth': {
    args: { r: 'whole' },
    describe: (args) => t('course.check.phi-smooth', { r: superscript(num(args, 'r')) }),
    test(state, args) {
      const info = liveInfo(state);
      if (info === null) return computing();
      const r = num(args, 'r');
      if (info.smoothness < 0) return outcome(false, 'course.detail.notContinuous');
      return outcome(info.smoothness >= r, 'course.detail.smoothness', { k: superscript(info.smoothness) });
    },
  },
  'param-range': {
    args: { param: 'text', min: 'number', max: 'number' },
    describe: (args) => t('course.check.param-range', { param: String(args.param), min: num(args, 'min'), max: num(args, 'max') }),
    test(state, args) {
      const value = schemeParam(state, String(args.param));
      if (value === null) return outcome(false, 'course.detail.noParam', { param: String(args.param) });
      return outcome(value >= num(args, 'min') && value <= num(args, 'max'), 'course.detail.param', { param: String(args.param), value });
    },
  },
  'line-crossings': {
    args: { max: 'whole' },
    describe: (args) => t('course.check.line-crossings', { count: num(args, 'max') }),
    test(state, args) {
      const counts = lineCounts(state);
      if (counts === null) return state.teach.shape.line === null ? outcome(false, 'course.detail.noLine') : computing();
      return outcome(counts.curve <= num(args, 'max'), 'course.detail.crossings', { count: counts.curve });
    },
  },
  'variation-diminishing': {
    args: {},
    describe: () => t('course.check.variation-diminishing'),
    test(state) {
      const counts = lineCounts(state);
      if (counts === null) return state.teach.shape.line === null ? outcome(false, 'course.detail.noLine') : computing();
      return outcome(counts.curve <= counts.polygon, 'course.detail.bothCrossings', { curve: counts.curve, polygon: counts.polygon });
    },
  },
  'sf-monotone': { args: {}, describe: () => t('course.check.sf-monotone'), test: (state) => operatorShape(state, 'monotone') },
  'sf-convex': { args: {}, describe: () => t('course.check.sf-convex'), test: (state) => operatorShape(state, 'convex') },
  'totally-positive': {
    args: {},
    describe: () => t('course.check.totally-positive'),
    test(state) {
      const info = liveInfo(state);
      if (info === null) return computing();
      return outcome(info.totalPositivity.proven, info.totalPositivity.proven ? 'course.detail.tpProven' : 'course.detail.tpNot');
    },
  },
  'reproduces-linear': {
    args: {},
    describe: () => t('course.check.reproduces-linear'),
    test(state) {
      const info = liveInfo(state);
      if (info === null) return computing();
      return outcome(info.reproductionDegree >= 1, info.reproductionDegree >= 1 ? 'course.detail.reproduces' : 'course.detail.constantsOnly', { r: info.factors });
    },
  },
  'support-at-most': {
    args: { length: 'number' },
    describe: (args) => t('course.check.support-at-most', { length: num(args, 'length') }),
    test(state, args) {
      const info = liveInfo(state);
      if (info === null) return computing();
      const width = info.support[1] - info.support[0];
      return outcome(width <= num(args, 'length') + 1e-12, 'course.detail.support', { width: Number(width.toPrecision(4)) });
    },
  },
  'points-at-least': {
    args: { count: 'whole' },
    describe: (args) => t('course.check.points-at-least', { count: num(args, 'count') }),
    test: (state, args) => outcome(state.design.points.length >= num(args, 'count'), 'course.detail.points', { count: state.design.points.length }),
  },
  'figure-open': {
    args: { fig: 'text' },
    describe: (args) => t('course.check.figure-open', { fig: String(args.fig) }),
    test: (state, args) => {
      const { figure } = state.teach.lessons;
      return outcome(figure === String(args.fig).split('/')[0], figure === null ? 'course.detail.noFigure' : 'course.detail.figure', { fig: figure ?? '' });
    },
  },
  'function-mode': {
    args: {},
    describe: () => t('course.check.function-mode'),
    test: (state) => outcome(state.teach.analysis.functionMode, state.teach.analysis.functionMode ? 'course.detail.on' : 'course.detail.off'),
  },
  'bbasis-shown': {
    args: {},
    describe: () => t('course.check.bbasis-shown'),
    test: (state) => outcome(state.teach.analysis.bbasis.on, state.teach.analysis.bbasis.on ? 'course.detail.on' : 'course.detail.off'),
  },
};

export const CHECK_NAMES = Object.keys(CHECKS);

function operatorShape(state: AppState, which: 'monotone' | 'convex'): CheckOutcome {
  const { functionMode, finding } = state.teach.analysis;
  if (!functionMode) return outcome(false, 'course.detail.functionModeOff');
  const info = liveInfo(state);
  if (finding === null || info === null || JSON.stringify(finding.scheme) !== JSON.stringify(state.design.scheme)) return computing();
  const kept = finding[which].outcome === 'kept';
  return outcome(kept, kept ? 'course.detail.sfKept' : 'course.detail.sfLost', { f: finding.f });
}

/** What is wrong with a check's name or arguments, or null: the lesson schema asks before a lesson is used. */
export function checkArgsError(spec: CheckSpec): string | null {
  const def = Object.hasOwn(CHECKS, spec.check) ? CHECKS[spec.check] : undefined;
  if (def === undefined) return t('refuse.check.unknown', { name: quoted(spec.check), names: CHECK_NAMES.join(', ') });
  const args = spec.args ?? {};
  for (const name of Object.keys(args)) if (!Object.hasOwn(def.args, name)) return t('refuse.check.noArgument', { check: spec.check, name: quoted(name) });
  for (const [name, kind] of Object.entries(def.args)) {
    const value = args[name];
    if (value === undefined) return t('refuse.check.needsArgument', { check: spec.check, name });
    if (kind === 'text' ? typeof value !== 'string' : typeof value !== 'number') return t(kind === 'text' ? 'refuse.check.text' : 'refuse.check.number', { check: spec.check, name });
    if (kind === 'whole' && (!Number.isInteger(value) || (value as number) < 0)) return t('refuse.check.whole', { check: spec.check, name });
  }
  return null;
}

export const describeCheck = (spec: CheckSpec): string => CHECKS[spec.check]?.describe(spec.args ?? {}) ?? spec.check;

/** One check on the state; a check that does not exist never holds. */
export function evaluateCheck(spec: CheckSpec, state: AppState): CheckOutcome {
  const def = Object.hasOwn(CHECKS, spec.check) ? CHECKS[spec.check] : undefined;
  if (def === undefined || checkArgsError(spec) !== null) return { met: false, detail: checkArgsError(spec) ?? spec.check };
  return def.test(state, spec.args ?? {});
}

/** A task's status: done when every check holds; each check's outcome for the status line. */
export interface TaskStatus {
  readonly done: boolean;
  readonly pending: boolean;
  readonly checks: readonly (CheckOutcome & { readonly what: string })[];
}

export function taskStatus(task: LessonTask, state: AppState): TaskStatus {
  const checks = task.checks.map((spec) => ({ ...evaluateCheck(spec, state), what: describeCheck(spec) }));
  return { done: checks.every((c) => c.met === true), pending: checks.some((c) => c.met === null), checks };
}
