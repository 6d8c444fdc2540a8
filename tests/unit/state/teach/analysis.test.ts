import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import {
  bBasisIntervalError,
  initialAnalysis,
  intervalError,
  PRESETS,
  reduceAnalysis,
  type AnalysisAction,
  type AnalysisState,
} from '../../../../src/state/teach/analysis';
import { reduceTeach, initialTeach } from '../../../../src/state/teach/index';
import { checkExpression } from '../../../../src/core/expression/index';
import type { Scheme } from '../../../../src/state/types';

const run = (...actions: AnalysisAction[]): AnalysisState => actions.reduce(reduceAnalysis, initialAnalysis);
const bspline = (N: number): Scheme => ({ family: 'bspline', N, M: 2 });

describe('reduceAnalysis', () => {
  it('starts with function mode off, the paper\'s (10) on [−5, 5] and the B-basis off on [0, 4]', () => {
    expect(initialAnalysis.functionMode).toBe(false);
    expect(initialAnalysis.preset).toBe('paper10');
    expect(initialAnalysis.interval).toEqual([-5, 5]);
    expect(initialAnalysis.bbasis).toEqual({ on: false, alpha: 0, beta: 4 });
  });

  it('setFunctionMode turns function mode on and off, and an unchanged value keeps the same state object', () => {
    const on = run({ type: 'analysis/setFunctionMode', on: true });
    expect(on.functionMode).toBe(true);
    expect(reduceAnalysis(on, { type: 'analysis/setFunctionMode', on: true })).toBe(on);
  });

  it('setPreset sets the preset\'s expression and interval; editing the text forgets the preset', () => {
    const sin = run({ type: 'analysis/setPreset', preset: 'sin' });
    expect(sin).toMatchObject({ preset: 'sin', expression: 'sin(x)', interval: [-6, 6] });
    const edited = reduceAnalysis(sin, { type: 'analysis/setExpression', expression: 'sin(2x)' });
    expect(edited).toMatchObject({ preset: null, expression: 'sin(2x)', interval: [-6, 6] });
  });

  it('setExpression keeps text that does not parse, so no typing is lost', () => {
    expect(run({ type: 'analysis/setExpression', expression: 'sin(' }).expression).toBe('sin(');
  });

  it('setPreset ignores an unknown preset', () => {
    const state = run({ type: 'analysis/setPreset', preset: 'nope' as never });
    expect(state).toBe(initialAnalysis);
  });

  it('every preset parses, and (10) is 12.25 − x² inside [−3.5, 3.5] and 0 outside', () => {
    for (const spec of Object.values(PRESETS)) expect(checkExpression(spec.expression).ok).toBe(true);
    const f = checkExpression(PRESETS.paper10.expression);
    if (!f.ok) throw new Error(f.error);
    expect(f.f(0)).toBe(12.25);
    expect(f.f(3)).toBe(12.25 - 9);
    expect(f.f(3.5) === 0).toBe(true);
    expect(f.f(-4)).toBe(0);
  });

  it('setInterval accepts a < b and ignores anything else', () => {
    expect(run({ type: 'analysis/setInterval', interval: [-2, 3] }).interval).toEqual([-2, 3]);
    for (const interval of [[3, 3], [4, 1], [NaN, 1], [0, Infinity], [0, 1000]] as const) {
      expect(run({ type: 'analysis/setInterval', interval })).toBe(initialAnalysis);
    }
  });

  it('setCompareSchemes keeps the schemes with their styles, cycles styles when none are given, and null clears', () => {
    const fig1 = run({ type: 'analysis/setCompareSchemes', schemes: [bspline(2), bspline(3), bspline(4)], styles: ['solid', 'dashed', 'dotted'] });
    expect(fig1.compare).toEqual({ schemes: [bspline(2), bspline(3), bspline(4)], styles: ['solid', 'dashed', 'dotted'] });
    const plain = run({ type: 'analysis/setCompareSchemes', schemes: [bspline(2), bspline(3)] });
    expect(plain.compare?.styles).toEqual(['solid', 'dashed']);
    expect(reduceAnalysis(fig1, { type: 'analysis/setCompareSchemes', schemes: null }).compare).toBeNull();
    expect(run({ type: 'analysis/setCompareSchemes', schemes: [] }).compare).toBeNull();
  });

  it('setBBasis takes integer α < β; an invalid interval still switches the panel but keeps the old [α, β]', () => {
    expect(run({ type: 'analysis/setBBasis', on: true, alpha: -1, beta: 5 }).bbasis).toEqual({ on: true, alpha: -1, beta: 5 });
    expect(run({ type: 'analysis/setBBasis', on: true, alpha: 2, beta: 2 }).bbasis).toEqual({ on: true, alpha: 0, beta: 4 });
    expect(run({ type: 'analysis/setBBasis', on: true, alpha: 0.5, beta: 2 }).bbasis).toEqual({ on: true, alpha: 0, beta: 4 });
  });

  it('the slice is reached through reduceTeach and leaves the other slices alone', () => {
    const teach = reduceTeach(initialTeach, { type: 'analysis/setFunctionMode', on: true });
    expect(teach.analysis.functionMode).toBe(true);
    expect(teach.lessons).toBe(initialTeach.lessons);
    expect(teach.shape).toBe(initialTeach.shape);
  });

  it('no sequence of actions leaves an invalid interval or [α, β]', () => {
    const action: fc.Arbitrary<AnalysisAction> = fc.oneof(
      fc.record({ type: fc.constant('analysis/setInterval' as const), interval: fc.tuple(fc.double(), fc.double()) }),
      fc.record({ type: fc.constant('analysis/setBBasis' as const), on: fc.boolean(), alpha: fc.integer({ min: -50, max: 50 }), beta: fc.oneof(fc.integer({ min: -50, max: 50 }), fc.double()) }),
      fc.record({ type: fc.constant('analysis/setPreset' as const), preset: fc.constantFrom('paper10', 'abs', 'step', 'sin', 'ramp') }),
      fc.record({ type: fc.constant('analysis/setExpression' as const), expression: fc.string() }),
    );
    fc.assert(fc.property(fc.array(action, { maxLength: 20 }), (actions) => {
      const state = actions.reduce(reduceAnalysis, initialAnalysis);
      expect(intervalError(...state.interval)).toBeNull();
      expect(bBasisIntervalError(state.bbasis.alpha, state.bbasis.beta)).toBeNull();
    }));
  });
});

describe('intervalError and bBasisIntervalError', () => {
  it('name the bound and the rule', () => {
    expect(intervalError(1, 1)).toBe('a must be less than b (got a = 1, b = 1).');
    expect(intervalError(NaN, 1)).toBe('a must be a number.');
    expect(intervalError(0, 201)).toBe('b − a must be at most 200 (got 201).');
    expect(bBasisIntervalError(0.5, 2)).toBe('α must be an integer.');
    expect(bBasisIntervalError(3, 1)).toBe('α must be less than β (got α = 3, β = 1).');
    expect(bBasisIntervalError(0, 33)).toBe('β − α must be at most 32 (got 33).');
    expect(bBasisIntervalError(0, 4)).toBeNull();
  });
});
