import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { computeFrame } from '../../../../src/worker/compute';
import type { FrameResult } from '../../../../src/worker/protocol';
import { initialState } from '../../../../src/state/defaults';
import type { AppState, Design, Point } from '../../../../src/state/types';
import { changeSentence, summaryOf } from '../../../../src/ui/nonvisual/liveSummary';
import { createLiveDescription } from '../../../../src/ui/nonvisual/liveDescription';
import { frameRequest } from '../../worker/fixtures';

/** The square Π, closed: every scheme of the papers draws it as a convex curve. */
const SQUARE: Point[] = [[0, 0], [1, 0], [1, 1], [0, 1]];
/** A dart: one vertex pushed inside, so the curve bends both ways. */
const DART: Point[] = [[0, 0], [1, 0], [0.5, 0.3], [1, 1], [0, 1]];

function design(h: number, points: Point[] = SQUARE): Design {
  return { scheme: { family: 'pitolli', h, N: 2, M: 2 }, points, closed: true, ends: 'free', level: 4 };
}

function frameOf(d: Design): FrameResult {
  const result = computeFrame(frameRequest(1, { scheme: d.scheme, points: new Float64Array(d.points.flat()), level: 5, phiLevel: 5 }));
  if (result.type !== 'frame') throw new Error(result.error);
  return result;
}

describe('the live sentence', () => {
  it('names the parameter that moved, then the curve, φ’s sign and its smoothness', () => {
    // Pitolli h = 1 is Chaikin's scheme: φ the quadratic B-spline, C¹ and ≥ 0; h = 0.5 keeps the square convex too.
    const before = summaryOf(design(0.5), frameOf(design(0.5)));
    const after = summaryOf(design(1), frameOf(design(1)));
    expect(changeSentence(before, after)).toBe('h 0.5 to 1: curve still convex, 0 inflections; φ ≥ 0; C¹');
  });

  it('says “now” when the shape changed, and “polygon changed” for a moved point', () => {
    const before = summaryOf(design(1), frameOf(design(1)));
    const dart = design(1, DART);
    expect(changeSentence(before, summaryOf(dart, frameOf(dart)))).toMatch(/^polygon changed: curve now not convex, \d+ inflections; φ ≥ 0; C¹$/);
  });

  it('says nothing when the design is the same', () => {
    const summary = summaryOf(design(1), frameOf(design(1)));
    expect(changeSentence(summary, summary)).toBeNull();
  });
});

describe('the live description', () => {
  beforeEach(() => vi.useFakeTimers());
  afterEach(() => vi.useRealTimers());

  const stateOf = (d: Design, dragging = false): AppState => {
    const state = initialState(d);
    return { ...state, design: d, history: { ...state.history, gestureStart: dragging ? d : null } };
  };

  it('speaks after an edit, never during a drag, at most once a second, and the last edit wins', () => {
    const region = { textContent: '' } as HTMLElement;
    let now = 0;
    const live = createLiveDescription(region, () => now);
    const [one, half, quarter] = [design(1), design(0.5), design(0.25)];
    live.render(stateOf(one), frameOf(one));
    expect(region.textContent).toBe('');
    live.render(stateOf(half, true), frameOf(half));
    expect(region.textContent).toBe('');
    live.render(stateOf(half), frameOf(half));
    // Said in a task of its own, not in the frame that drew the edit.
    expect(region.textContent).toBe('');
    vi.advanceTimersByTime(0);
    expect(region.textContent).toMatch(/^h 1 to 0\.5: /);
    now = 300;
    live.render(stateOf(quarter), frameOf(quarter));
    live.render(stateOf(one), frameOf(one));
    expect(region.textContent).toMatch(/^h 1 to 0\.5: /);
    now = 1000;
    vi.advanceTimersByTime(700);
    expect(region.textContent).toMatch(/^h 0\.5 to 1: /);
  });
});
