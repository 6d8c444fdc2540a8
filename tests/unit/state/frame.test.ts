import { describe, expect, it } from 'vitest';
import { defaultDesign, initialState } from '../../../src/state/defaults';
import { frameParams, planFrame, samePlan, type FramePlan } from '../../../src/state/planFrame';
import { reduce } from '../../../src/state/reducer';
import type { AppState } from '../../../src/state/types';
import type { FrameResult } from '../../../src/worker/protocol';
import { frameResult } from '../worker/fixtures';

const plan = (levelNote: string | null, level = 3): FramePlan => ({ design: defaultDesign, level, phiLevel: 6, levels: 0, levelNote, capped: levelNote !== null, where: 'worker' });
const withWarning = (id: number, warning?: string): FrameResult => ({ ...frameResult(id), ...(warning === undefined ? {} : { warning }) });
const texts = (state: AppState, kind: string) => state.notices.filter((n) => n.kind === kind).map((n) => n.text);

describe('the frame actions', () => {
  it('frameRequested records the request and says a lowered level once per new note', () => {
    let state = reduce(initialState(), { type: 'frame/requested', id: 1, plan: plan('level 12 would draw 2·10^6 points; drawing level 9') });
    state = reduce(state, { type: 'frame/requested', id: 2, plan: plan('level 12 would draw 2·10^6 points; drawing level 9') });
    expect(state.frame.request?.id).toBe(2);
    expect(texts(state, 'info')).toEqual(['The level was lowered: level 12 would draw 2·10^6 points; drawing level 9.']);
    state = reduce(state, { type: 'frame/requested', id: 3, plan: plan(null) });
    expect(state.frame.levelNote).toBeNull();
    state = reduce(state, { type: 'frame/requested', id: 4, plan: plan('level 10 would draw 3·10^5 points; drawing level 9') });
    expect(texts(state, 'info')).toHaveLength(2);
  });

  it('frameReceived keeps the frame, tells a new warning once, and takes back the error notice of the last failure', () => {
    let state = reduce(initialState(), { type: 'frame/failed', error: 'points: too few', restarted: false });
    state = reduce(state, { type: 'frame/failed', error: 'points: too few', restarted: false });
    expect(texts(state, 'error')).toEqual(['points: too few']);
    expect(state.frame.error).toBe('points: too few');
    const first = withWarning(3, 'Interpolated ends are not available here');
    state = reduce(state, { type: 'frame/received', result: first });
    state = reduce(state, { type: 'frame/received', result: withWarning(4, 'Interpolated ends are not available here') });
    expect(texts(state, 'error')).toEqual([]);
    expect(texts(state, 'warning')).toEqual(['Interpolated ends are not available here']);
    expect(state.frame).toMatchObject({ error: null, warning: 'Interpolated ends are not available here' });
    expect(state.frame.result?.id).toBe(4);
  });

  it('frameFailed drops the frame, unless the worker was restarted: then the frame stays and each restart is told, in one notice', () => {
    let state = reduce(initialState(), { type: 'frame/received', result: frameResult(1) });
    state = reduce(state, { type: 'frame/failed', error: 'The computation stopped unexpectedly and was restarted.', restarted: true });
    const first = state.notices.at(-1)!.id;
    state = reduce(state, { type: 'frame/failed', error: 'The computation stopped unexpectedly and was restarted.', restarted: true });
    expect(state.frame.result?.id).toBe(1);
    // Notices are deduplicated: the second restart replaces the first notice (a new one, so it is announced again).
    expect(texts(state, 'error')).toHaveLength(1);
    expect(state.notices.at(-1)!.id).toBeGreaterThan(first);
    state = reduce(state, { type: 'frame/failed', error: 'level must be an integer ≥ 0, got -1.', restarted: false });
    expect(state.frame.result).toBeNull();
  });

  it('leave the design and its history alone', () => {
    const start = initialState();
    const state = reduce(start, { type: 'frame/received', result: frameResult(1) });
    expect(state.design).toBe(start.design);
    expect(state.history).toBe(start.history);
  });
});

describe('planFrame(state, view, rate)', () => {
  it('resolves the auto level for the view, and asks for level polygons (at most 6) only when they are shown', () => {
    const state = initialState();
    const coarse = planFrame(state, { pixelsPerUnit: 1 }, null)!;
    const fine = planFrame(state, { pixelsPerUnit: 1000 }, null)!;
    expect(fine.level).toBeGreaterThan(coarse.level);
    expect(fine.levels).toBe(0);
    expect(planFrame({ ...state, showLevels: true }, { pixelsPerUnit: 1000 }, null)!.levels).toBe(Math.min(fine.level, 6));
  });

  it('says why a level was lowered, and gives null for a scheme that makes no mask', () => {
    const state = initialState({ ...defaultDesign, level: 12 });
    expect(planFrame(state, { pixelsPerUnit: 100 }, null)).toMatchObject({ level: 9, levelNote: expect.stringMatching(/^level 12 would draw/) });
    const broken = initialState({ ...defaultDesign, scheme: { family: 'pitolli', h: 0.5, N: 2, M: 7 } });
    expect(planFrame(broken, { pixelsPerUnit: 100 }, null)).toBeNull();
  });

  it('asks again only when the design, the levels or the view changed', () => {
    const state = initialState();
    const a = planFrame(state, { pixelsPerUnit: 200 }, null);
    expect(samePlan(a, planFrame(state, { pixelsPerUnit: 200 }, null))).toBe(true);
    expect(samePlan(a, planFrame({ ...state, showLevels: true }, { pixelsPerUnit: 200 }, null))).toBe(false);
    expect(samePlan(a, planFrame(reduce(state, { type: 'design/setClosed', closed: false }), { pixelsPerUnit: 200 }, null))).toBe(false);
    expect(samePlan(a, null)).toBe(false);
  });

  it('frameParams gives the points interleaved and the levels of the plan', () => {
    const params = frameParams(planFrame(initialState(), { pixelsPerUnit: 200 }, null)!);
    expect(Array.from(params.points)).toEqual(defaultDesign.points.flat());
    expect(params).toMatchObject({ closed: true, ends: 'free', scheme: defaultDesign.scheme });
  });
});
