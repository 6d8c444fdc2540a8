import { describe, expect, test } from 'vitest';
import { maskInfo } from '../../../../src/core/index';
import { makeMask } from '../../../../src/schemes/index';
import { CHECK_NAMES, checkArgsError, evaluateCheck, taskStatus } from '../../../../src/state/course/checks';
import type { CheckSpec } from '../../../../src/state/course/lesson';
import { initialState } from '../../../../src/state/defaults';
import type { OperatorFinding } from '../../../../src/state/teach/analysis';
import type { AppState, Point, Scheme } from '../../../../src/state/types';
import { computeFrame } from '../../../../src/worker/compute';
import type { FrameResult } from '../../../../src/worker/protocol';

/*
 * Each check against values known apart from the code under test: the papers' statements about a scheme (Pitolli
 * §3: φ_{h,2,2} is C⁰, φ_{h,2,3} is C¹, both totally positive for h in [0, 1]; the four-point scheme's φ is C¹ with
 * negative lobes), and hand-drawn frames whose convexity or crossings are seen at a glance.
 */

const PI_C: Point[] = [[0, 0], [1, 0], [0.5, 0.6667], [1, 1], [0, 1]];
const SQUARE: Point[] = [[0, 0], [1, 0], [1, 1], [0, 1]];
const FOUR_POINT: Scheme = { family: 'custom', M: 2, a: [-1 / 16, 0, 9 / 16, 1, 9 / 16, 0, -1 / 16] };
const CHAIKIN: Scheme = { family: 'bspline', N: 2, M: 2 };
const pitolli = (h: number, M: number): Scheme => ({ family: 'pitolli', h, N: 2, M });

function designed(scheme: Scheme, points: readonly Point[] = PI_C, closed = true): AppState {
  const state = initialState();
  return { ...state, design: { ...state.design, scheme, points, closed } };
}

/** The state with the frame the worker computes for its design, as the app has it once the frame is back. */
function computed(state: AppState): AppState {
  const result = computeFrame({
    type: 'frame', id: 1, scheme: state.design.scheme, points: Float64Array.from(state.design.points.flat()),
    closed: state.design.closed, ends: 'free', level: 6, phiLevel: 7, levels: 0,
  });
  if (result.type !== 'frame') throw new Error(result.error);
  return withFrame(state, result);
}

const withFrame = (state: AppState, result: FrameResult): AppState => ({ ...state, frame: { ...state.frame, result } });

/** A frame drawn by hand: the curve and φ given, the rest Chaikin's. */
function handFrame(state: AppState, curve: readonly number[], phi: readonly number[] = [0, 1, 0]): AppState {
  return withFrame(state, {
    type: 'frame', id: 1, scheme: state.design.scheme, mask: new Float64Array([0.25, 0.75, 0.75, 0.25]), dilation: 2,
    curve: Float64Array.from(curve), phi: { x: Float64Array.from(phi, (_, i) => i), y: Float64Array.from(phi) }, phiLevel: 0,
    levels: [], info: maskInfo(makeMask(CHAIKIN)), level: 2, computeMs: 0, schemeMs: 0,
  });
}

const met = (spec: CheckSpec, state: AppState): boolean | null => evaluateCheck(spec, state).met;
const withLine = (state: AppState, from: Point, to: Point): AppState => ({ ...state, teach: { ...state.teach, shape: { ...state.teach.shape, line: { from, to } } } });
const withAnalysis = (state: AppState, patch: Partial<AppState['teach']['analysis']>): AppState => ({ ...state, teach: { ...state.teach, analysis: { ...state.teach.analysis, ...patch } } });

describe('every documented check', () => {
  test('is tested here', () => {
    const tested = ['curve-convex', 'polygon-convex', 'phi-nonnegative', 'phi-smooth', 'param-range', 'line-crossings', 'variation-diminishing',
      'sf-monotone', 'sf-convex', 'totally-positive', 'reproduces-linear', 'support-at-most', 'points-at-least', 'figure-open', 'function-mode', 'bbasis-shown'];
    expect([...CHECK_NAMES].sort()).toEqual([...tested].sort());
  });

  test('a check waiting for its frame is neither met nor failed: the scheme on screen differs from the frame\'s', () => {
    const stale = { ...computed(designed(pitolli(0.5, 3))), design: designed(pitolli(0.25, 3)).design };
    for (const check of ['curve-convex', 'phi-nonnegative', 'totally-positive', 'reproduces-linear']) expect(met({ check }, stale)).toBeNull();
    expect(met({ check: 'phi-smooth', args: { r: 1 } }, stale)).toBeNull();
    expect(met({ check: 'curve-convex' }, designed(CHAIKIN))).toBeNull();
  });
});

describe('curve-convex and polygon-convex', () => {
  test('Chaikin on the unit square draws a convex curve; Π_c (its third point dents it) is not convex, nor its curve', () => {
    expect(met({ check: 'curve-convex' }, computed(designed(CHAIKIN, SQUARE)))).toBe(true);
    expect(met({ check: 'polygon-convex' }, designed(CHAIKIN, SQUARE))).toBe(true);
    expect(met({ check: 'curve-convex' }, computed(designed(pitolli(0.5, 3))))).toBe(false);
    expect(met({ check: 'polygon-convex' }, designed(pitolli(0.5, 3)))).toBe(false);
  });

  test('Π_c with its third point pulled out to (1.3, 0.5) is convex, and so is its curve (Pitolli §1)', () => {
    const pulled: Point[] = [[0, 0], [1, 0], [1.3, 0.5], [1, 1], [0, 1]];
    expect(met({ check: 'polygon-convex' }, designed(pitolli(0.5, 3), pulled))).toBe(true);
    expect(met({ check: 'curve-convex' }, computed(designed(pitolli(0.5, 3), pulled)))).toBe(true);
  });

  test('hand-drawn curves: an arrow head is not convex, a hexagon is', () => {
    const state = designed(CHAIKIN, SQUARE);
    expect(met({ check: 'curve-convex' }, handFrame(state, [0, 0, 2, 0, 2, 2, 1, 0.5, 0, 2]))).toBe(false);
    expect(met({ check: 'curve-convex' }, handFrame(state, [1, 0, 2, 0.5, 2, 1.5, 1, 2, 0, 1.5, 0, 0.5]))).toBe(true);
  });

  test('open: an arc that turns one way is convex, an S is not', () => {
    const arc: Point[] = [[0, 0], [1, 1], [2, 1.5], [3, 1.6]];
    const s: Point[] = [[0, 0], [1, 1], [2, 0], [3, 1]];
    expect(met({ check: 'polygon-convex' }, designed(CHAIKIN, arc, false))).toBe(true);
    expect(met({ check: 'polygon-convex' }, designed(CHAIKIN, s, false))).toBe(false);
    expect(met({ check: 'curve-convex' }, computed(designed(CHAIKIN, arc, false)))).toBe(true);
    expect(met({ check: 'curve-convex' }, computed(designed(CHAIKIN, s, false)))).toBe(false);
  });
});

describe('phi-nonnegative', () => {
  test('a B-spline and a Pitolli ripplet are ≥ 0; the four-point scheme\'s φ dips below 0', () => {
    expect(met({ check: 'phi-nonnegative' }, computed(designed(CHAIKIN)))).toBe(true);
    expect(met({ check: 'phi-nonnegative' }, computed(designed(pitolli(0.25, 2))))).toBe(true);
    const four = evaluateCheck({ check: 'phi-nonnegative' }, computed(designed(FOUR_POINT)));
    expect(four.met).toBe(false);
    expect(four.detail).toMatch(/^φ dips to −0\.\d+ of its peak$/);
  });

  test('hand-drawn φ: a sample of −0.1 against a peak of 1 fails, rounding noise of −1e−12 does not', () => {
    const state = designed(CHAIKIN);
    const dip = evaluateCheck({ check: 'phi-nonnegative' }, handFrame(state, [0, 0, 1, 1], [0, 1, -0.1, 0]));
    expect(dip).toEqual({ met: false, detail: 'φ dips to −0.1 of its peak' });
    expect(met({ check: 'phi-nonnegative' }, handFrame(state, [0, 0, 1, 1], [0, 1, -1e-12, 0]))).toBe(true);
  });
});

describe('phi-smooth', () => {
  test('Pitolli §3: φ_{1/2,2,2} is C⁰ and not C¹; φ_{1/2,2,3} is C¹', () => {
    const m2 = computed(designed(pitolli(0.5, 2)));
    expect(met({ check: 'phi-smooth', args: { r: 0 } }, m2)).toBe(true);
    expect(met({ check: 'phi-smooth', args: { r: 1 } }, m2)).toBe(false);
    expect(met({ check: 'phi-smooth', args: { r: 1 } }, computed(designed(pitolli(0.5, 3))))).toBe(true);
  });

  test('Chaikin\'s φ, the quadratic B-spline, is C¹ and not C²; the four-point scheme\'s is C¹', () => {
    const chaikin = computed(designed(CHAIKIN));
    expect(met({ check: 'phi-smooth', args: { r: 1 } }, chaikin)).toBe(true);
    expect(met({ check: 'phi-smooth', args: { r: 2 } }, chaikin)).toBe(false);
    expect(evaluateCheck({ check: 'phi-smooth', args: { r: 1 } }, chaikin).detail).toBe('φ is C¹');
    expect(met({ check: 'phi-smooth', args: { r: 1 } }, computed(designed(FOUR_POINT)))).toBe(true);
  });

  test('the Haar mask a = (1, 1), whose φ is the box χ[0,1), is C^r for no r', () => {
    const broken = computed(designed({ family: 'custom', M: 2, a: [1, 1] }));
    expect(evaluateCheck({ check: 'phi-smooth', args: { r: 0 } }, broken)).toEqual({ met: false, detail: 'φ is not shown continuous' });
  });
});

describe('param-range', () => {
  const range = (min: number, max: number, param = 'h'): CheckSpec => ({ check: 'param-range', args: { param, min, max } });
  test('h = 0.25 lies in [0.2, 0.3], its ends included; h = 0.5 does not', () => {
    expect(met(range(0.2, 0.3), designed(pitolli(0.25, 2)))).toBe(true);
    expect(met(range(0.25, 0.25), designed(pitolli(0.25, 2)))).toBe(true);
    expect(met(range(0.2, 0.3), designed(pitolli(0.5, 2)))).toBe(false);
    expect(met(range(3, 3, 'M'), designed(pitolli(0.5, 3)))).toBe(true);
  });
  test('a scheme without the parameter fails, saying so', () => {
    expect(evaluateCheck(range(0, 1), designed(CHAIKIN))).toEqual({ met: false, detail: 'this scheme has no parameter h' });
  });
});

describe('line-crossings and variation-diminishing', () => {
  // A zigzag polygon and, as its "curve", a zigzag with one tooth fewer: the line y = 0.5 cuts them 4 and 2 times.
  const zig: Point[] = [[0, 0], [1, 1], [2, 0], [3, 1], [4, 0]];
  const open = designed(CHAIKIN, zig, false);
  const drawn = handFrame(open, [0, 0, 1.5, 1, 3, 0, 4, 0]);
  const across = withLine(drawn, [-1, 0.5], [5, 0.5]);

  test('a curve cut twice crosses at most 2 times, not at most once', () => {
    expect(evaluateCheck({ check: 'line-crossings', args: { max: 2 } }, across)).toEqual({ met: true, detail: 'the curve crosses it 2 times' });
    expect(met({ check: 'line-crossings', args: { max: 1 } }, across)).toBe(false);
  });

  test('the curve crosses no more often than its polygon (2 ≤ 4), and a curve that crosses more fails', () => {
    expect(evaluateCheck({ check: 'variation-diminishing' }, across)).toEqual({ met: true, detail: 'the curve crosses it 2 times, the polygon 4 times' });
    const wild = withLine(handFrame(designed(CHAIKIN, [[0, 0], [4, 1]], false), [0, 0, 1, 1, 2, 0, 3, 1, 4, 0]), [-1, 0.5], [5, 0.5]);
    expect(met({ check: 'variation-diminishing' }, wild)).toBe(false);
  });

  test('a real curve: Chaikin on the zigzag is variation diminishing against a line through it', () => {
    const state = withLine(computed(open), [-1, 0.4], [5, 0.6]);
    expect(met({ check: 'variation-diminishing' }, state)).toBe(true);
  });

  test('without a line both fail, asking for one', () => {
    expect(evaluateCheck({ check: 'line-crossings', args: { max: 2 } }, drawn).detail).toMatch(/^no line yet/);
    expect(met({ check: 'variation-diminishing' }, drawn)).toBe(false);
  });
});

describe('sf-monotone and sf-convex', () => {
  const scheme = pitolli(0.5, 3);
  const finding = (monotone: 'kept' | 'lost', convex: 'kept' | 'lost', of: Scheme = scheme): OperatorFinding =>
    ({ scheme: of, f: 'the monotone ramp', monotone: { outcome: monotone }, convex: { outcome: convex } }) as unknown as OperatorFinding;
  const base = computed(designed(scheme));

  test('they read what Function mode found for the scheme on screen', () => {
    const on = withAnalysis(base, { functionMode: true, finding: finding('kept', 'lost') });
    expect(evaluateCheck({ check: 'sf-monotone' }, on)).toEqual({ met: true, detail: 'kept for the monotone ramp' });
    expect(evaluateCheck({ check: 'sf-convex' }, on)).toEqual({ met: false, detail: 'lost for the monotone ramp' });
    expect(met({ check: 'sf-monotone' }, withAnalysis(base, { functionMode: true, finding: finding('lost', 'kept') }))).toBe(false);
  });

  test('Function mode off fails; a finding for another scheme, or none yet, waits', () => {
    expect(evaluateCheck({ check: 'sf-monotone' }, withAnalysis(base, { functionMode: false, finding: finding('kept', 'kept') }))).toEqual({ met: false, detail: 'Function mode is off' });
    expect(met({ check: 'sf-monotone' }, withAnalysis(base, { functionMode: true, finding: finding('kept', 'kept', pitolli(0.25, 3)) }))).toBeNull();
    expect(met({ check: 'sf-convex' }, withAnalysis(base, { functionMode: true, finding: null }))).toBeNull();
  });
});

describe('totally-positive, reproduces-linear, support-at-most', () => {
  test('Pitolli proves φ_{h,2,M} totally positive for h in [0, 1]; nobody proves the four-point scheme\'s', () => {
    expect(met({ check: 'totally-positive' }, computed(designed(pitolli(0.5, 3))))).toBe(true);
    expect(met({ check: 'totally-positive' }, computed(designed(pitolli(0.25, 2))))).toBe(true);
    expect(met({ check: 'totally-positive' }, computed(designed(FOUR_POINT)))).toBe(false);
  });

  test('Chaikin (symmetric, two factors) reproduces linear functions; the Haar mask (1, 1), one factor, only constants', () => {
    expect(met({ check: 'reproduces-linear' }, computed(designed(CHAIKIN)))).toBe(true);
    expect(met({ check: 'reproduces-linear' }, computed(designed({ family: 'custom', M: 2, a: [1, 1] })))).toBe(false);
  });

  test('Chaikin\'s φ, a mask of 4 with M = 2, has support (4 − 1)/(2 − 1) = 3', () => {
    const state = computed(designed(CHAIKIN));
    expect(evaluateCheck({ check: 'support-at-most', args: { length: 3 } }, state)).toEqual({ met: true, detail: 'its support has length 3' });
    expect(met({ check: 'support-at-most', args: { length: 2.5 } }, state)).toBe(false);
  });
});

describe('the state checks', () => {
  test('points-at-least counts the control points: Π_c has 5', () => {
    expect(met({ check: 'points-at-least', args: { count: 5 } }, designed(CHAIKIN))).toBe(true);
    expect(met({ check: 'points-at-least', args: { count: 6 } }, designed(CHAIKIN))).toBe(false);
  });

  test('figure-open names a figure, a part of it included', () => {
    const state = initialState();
    const open = { ...state, teach: { ...state.teach, lessons: { ...state.teach.lessons, figure: 'pitolli-4' } } };
    expect(met({ check: 'figure-open', args: { fig: 'pitolli-4' } }, open)).toBe(true);
    expect(met({ check: 'figure-open', args: { fig: 'pitolli-4/2' } }, open)).toBe(true);
    expect(met({ check: 'figure-open', args: { fig: 'pitolli-5' } }, open)).toBe(false);
    expect(evaluateCheck({ check: 'figure-open', args: { fig: 'pitolli-4' } }, state)).toEqual({ met: false, detail: 'no figure is open' });
  });

  test('function-mode and bbasis-shown read their switches', () => {
    const state = initialState();
    expect(met({ check: 'function-mode' }, state)).toBe(false);
    expect(met({ check: 'function-mode' }, withAnalysis(state, { functionMode: true }))).toBe(true);
    expect(met({ check: 'bbasis-shown' }, state)).toBe(false);
    expect(met({ check: 'bbasis-shown' }, withAnalysis(state, { bbasis: { ...state.teach.analysis.bbasis, on: true } }))).toBe(true);
  });
});

describe('a task and the check arguments', () => {
  test('a task is done when every check holds, pending while one waits', () => {
    const state = computed(designed(pitolli(0.5, 3)));
    const task = { text: '', hints: [], checks: [{ check: 'phi-nonnegative' }, { check: 'phi-smooth', args: { r: 1 } }] };
    expect(taskStatus(task, state)).toMatchObject({ done: true, pending: false });
    expect(taskStatus({ ...task, checks: [...task.checks, { check: 'phi-smooth', args: { r: 2 } }] }, state)).toMatchObject({ done: false, pending: false });
    expect(taskStatus(task, designed(pitolli(0.5, 3)))).toMatchObject({ done: false, pending: true });
  });

  test.each([
    [{ check: 'nope' }, "unknown check 'nope'"],
    [{ check: 'param-range', args: { param: 'h', min: 0 } }, 'needs the argument max'],
    [{ check: 'param-range', args: { param: 1, min: 0, max: 1 } }, 'param must be text'],
    [{ check: 'line-crossings', args: { max: -1 } }, 'a whole number ≥ 0'],
    [{ check: 'phi-nonnegative', args: { r: 1 } }, "takes no argument 'r'"],
    [{ check: 'toString' }, "unknown check 'toString'"],
  ])('%j is refused: %s', (spec, message) => {
    expect(checkArgsError(spec as CheckSpec)).toContain(message);
    expect(met(spec as CheckSpec, initialState())).toBe(false);
  });
});
