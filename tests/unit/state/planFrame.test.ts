import { describe, expect, it } from 'vitest';
import { MAX_CURVE_POINTS, MAX_LEVEL, MAX_SHOWN_LEVELS, MAX_VALUES, MAX_WORK, SYNC_ALWAYS_VALUES, SYNC_MS, SYNC_VALUES } from '../../../src/core/budgets';
import { MAX_VALUES as CORE_MAX_VALUES, MAX_WORK as CORE_MAX_WORK } from '../../../src/core/index';
import { defaultDesign, initialState } from '../../../src/state/defaults';
import { frameParams, framePlace, planFrame } from '../../../src/state/planFrame';
import type { AppState, Design } from '../../../src/state/types';
import { computeFrame } from '../../../src/worker/compute';

const VIEW = { pixelsPerUnit: 300 };
const withDesign = (design: Partial<Design>, showLevels = false): AppState => ({ ...initialState(), design: { ...defaultDesign, ...design }, showLevels });

describe('the budgets', () => {
  it('hold the caps the issue names, and core reads the same ones', () => {
    expect([MAX_CURVE_POINTS, MAX_VALUES, MAX_WORK, MAX_LEVEL]).toEqual([2 ** 18, 2 ** 22, 2 ** 27, 12]);
    expect([CORE_MAX_VALUES, CORE_MAX_WORK]).toEqual([MAX_VALUES, MAX_WORK]);
    expect(SYNC_ALWAYS_VALUES).toBeLessThan(SYNC_VALUES);
  });
});

describe('framePlace', () => {
  it('computes a small frame locally however slow the recent frames were', () => {
    expect(framePlace(SYNC_ALWAYS_VALUES, 1)).toBe('local');
  });

  it('computes a middle-sized frame locally unless the rate says it takes over SYNC_MS', () => {
    const values = SYNC_ALWAYS_VALUES + 1;
    expect(framePlace(values, null)).toBe('local');
    expect(framePlace(values, SYNC_MS / values)).toBe('local');
    expect(framePlace(values, (2 * SYNC_MS) / values)).toBe('worker');
  });

  it('sends a frame over SYNC_VALUES to the worker even at no cost', () => {
    expect(framePlace(SYNC_VALUES + 1, 0)).toBe('worker');
    expect(framePlace(Number.POSITIVE_INFINITY, null)).toBe('worker');
  });
});

describe('planFrame(state, view, rate)', () => {
  it('plans the default scene locally, uncapped, with no note', () => {
    const plan = planFrame(withDesign({}), VIEW, null)!;
    expect(plan).toMatchObject({ capped: false, levelNote: null, where: 'local', levels: 0 });
    expect(plan.level).toBeGreaterThan(0);
  });

  it('is pure: the same state, view and rate give an equal plan', () => {
    const state = withDesign({ level: 5 }, true);
    expect(planFrame(state, VIEW, 1e-6)).toEqual(planFrame(state, VIEW, 1e-6));
  });

  it('caps the level so that a closed curve of the 4-point default has at most 2^18 points, and says why', () => {
    // The default design is a closed Pitolli M = 3 curve: its count is n·3^J, so level 12 is over the cap.
    const plan = planFrame(withDesign({ level: 12 }), VIEW, null)!;
    const n = defaultDesign.points.length;
    expect(plan.capped).toBe(true);
    expect(n * 3 ** plan.level).toBeLessThanOrEqual(MAX_CURVE_POINTS);
    expect(n * 3 ** (plan.level + 1)).toBeGreaterThan(MAX_CURVE_POINTS);
    expect(plan.levelNote).toMatch(new RegExp(`^level 12 would draw .* points; drawing level ${plan.level}$`));
  });

  it('asks for at most MAX_SHOWN_LEVELS level polygons, and none when they are hidden', () => {
    expect(planFrame(withDesign({ level: 9 }, true), VIEW, null)!.levels).toBe(Math.min(9, MAX_SHOWN_LEVELS));
    expect(planFrame(withDesign({ level: 9 }, false), VIEW, null)!.levels).toBe(0);
  });

  it('sends a capped, large frame to the worker once the rate is slow', () => {
    const state = withDesign({ level: 12 });
    expect(planFrame(state, VIEW, 1)!.where).toBe('worker');
  });

  it('returns null for a scheme that cannot make a mask', () => {
    expect(planFrame(withDesign({ scheme: { family: 'bspline', N: 2.5, M: 2 } }), VIEW, null)).toBeNull();
  });

  it('is the only planner: the worker computes the planned level, polygons and φ level as they are', () => {
    // Level 12 of the default closed Pitolli M = 3 design is over the cap, so the plan lowers it; the worker must not lower it again.
    const plan = planFrame(withDesign({ level: 12 }, true), VIEW, null)!;
    const response = computeFrame({ ...frameParams(plan), type: 'frame', id: 1 });
    if (response.type !== 'frame') throw new Error(response.error);
    expect(response.level).toBe(plan.level);
    expect(response.levels).toHaveLength(plan.levels);
    expect(response.phiLevel).toBe(plan.phiLevel);
    expect(response.curve.length).toBe(2 * defaultDesign.points.length * 3 ** plan.level);
  });
});
