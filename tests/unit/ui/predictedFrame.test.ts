import { describe, expect, it } from 'vitest';
import { limitPoints, maskInfo, refinableValues } from '../../../src/core/index';
import { makeMask } from '../../../src/schemes/index';
import { initialState } from '../../../src/state/defaults';
import type { AppState, Design, Point } from '../../../src/state/types';
import { createFramePredictor, movedPoint } from '../../../src/ui/predictedFrame';
import type { FrameResult } from '../../../src/worker/protocol';

const hexagon: readonly Point[] = Array.from({ length: 6 }, (_, i) => [Math.cos(i), Math.sin(2 * i)] as const);
const base: Design = { scheme: { family: 'pitolli', h: 0.5, N: 2, M: 3 }, points: hexagon, closed: true, ends: 'free', level: 'auto' };

/** A worker frame as computeFrame gives it: the exact limit points at `level` and φ at `phiLevel`. */
function frameOf(design: Design, id: number, level = 3, phiLevel = 5): FrameResult {
  const mask = makeMask(design.scheme);
  return {
    type: 'frame',
    id,
    scheme: design.scheme,
    mask: mask.coefficients.slice(),
    dilation: mask.dilation,
    curve: limitPoints(Float64Array.from(design.points.flat()), mask, level, { closed: design.closed }),
    phi: refinableValues(mask, phiLevel),
    phiLevel,
    levels: [],
    info: maskInfo(mask),
    level,
    capped: false,
    computeMs: 1,
    schemeMs: 0,
  };
}

const movePoint = (design: Design, index: number, point: Point): Design => ({
  ...design, points: design.points.map((p, i) => (i === index ? point : p)),
});

const stateOf = (design: Design, showLevels = false): AppState => ({ ...initialState(design), showLevels });

function maxDifference(a: Float64Array, b: Float64Array): number {
  let max = 0;
  for (let i = 0; i < a.length; i++) max = Math.max(max, Math.abs(a[i]! - b[i]!));
  return max;
}

describe('createFramePredictor().predict(frame, state)', () => {
  it.each([
    ['closed', base],
    ['open with free ends', { ...base, closed: false }],
    ['closed, where ends do not apply', { ...base, ends: 'interpolate' as const }],
  ])('draws the worker’s curve for a design with one moved point (%s) as the worker would, and leaves the frame as it was', (_, design) => {
    const predictor = createFramePredictor();
    predictor.requested(1, design);
    const frame = frameOf(design, 1);
    const curve = frame.curve.slice();
    const moved = movePoint(design, 2, [0.3, -0.7]);
    predictor.requested(2, moved);
    const prediction = predictor.predict(frame, stateOf(moved))!;
    expect(prediction.newestId).toBe(2);
    expect(maxDifference(prediction.frame.curve, frameOf(moved, 2).curve)).toBeLessThan(1e-12);
    expect(prediction.frame.phi).toBe(frame.phi);
    expect(frame.curve).toEqual(curve);
  });

  it('gives the same prediction object again when neither the frame nor the design changed', () => {
    const predictor = createFramePredictor();
    predictor.requested(1, base);
    const frame = frameOf(base, 1);
    const moved = movePoint(base, 0, [2, 2]);
    predictor.requested(2, moved);
    const state = stateOf(moved);
    expect(predictor.predict(frame, state)).toBe(predictor.predict(frame, state));
  });

  it.each<[string, (design: Design) => Design, boolean?]>([
    ['nothing moved', (d) => ({ ...d, points: [...d.points] })],
    ['two points moved', (d) => movePoint(movePoint(d, 1, [5, 5]), 3, [6, 6])],
    ['the scheme changed', (d) => ({ ...movePoint(d, 1, [5, 5]), scheme: { family: 'pitolli', h: 0.6, N: 2, M: 3 } })],
    ['a point was inserted', (d) => ({ ...d, points: [...d.points, [9, 9] as const] })],
    ['the polygon was opened', (d) => ({ ...movePoint(d, 1, [5, 5]), closed: false })],
    ['the level changed', (d) => ({ ...movePoint(d, 1, [5, 5]), level: 2 })],
    ['the control polygons are shown', (d) => movePoint(d, 1, [5, 5]), true],
  ])('does not predict when %s', (_, change, showLevels = false) => {
    const predictor = createFramePredictor();
    predictor.requested(1, base);
    const next = change(base);
    predictor.requested(2, next);
    expect(predictor.predict(frameOf(base, 1), stateOf(next, showLevels))).toBeNull();
  });

  it('does not predict an open curve with interpolated ends, whose basis is the blending B-basis', () => {
    const design: Design = { ...base, closed: false, ends: 'interpolate' };
    const predictor = createFramePredictor();
    predictor.requested(1, design);
    const moved = movePoint(design, 2, [1, 1]);
    predictor.requested(2, moved);
    expect(predictor.predict(frameOf(design, 1), stateOf(moved))).toBeNull();
  });

  it('does not predict without a frame or for a frame whose request it never saw', () => {
    const predictor = createFramePredictor();
    const moved = movePoint(base, 2, [1, 1]);
    expect(predictor.predict(null, stateOf(moved))).toBeNull();
    predictor.requested(2, moved);
    expect(predictor.predict(frameOf(base, 1), stateOf(moved))).toBeNull();
  });

  it('predicts a state that is ahead of the newest request, and names that request for the latency probe', () => {
    const predictor = createFramePredictor();
    predictor.requested(3, base);
    const moved = movePoint(base, 2, [1, 1]);
    const prediction = predictor.predict(frameOf(base, 3), stateOf(moved));
    expect(prediction).not.toBeNull();
    expect(prediction!.newestId).toBe(3);
  });

  it('does not predict when φ was sampled more coarsely than the curve', () => {
    const predictor = createFramePredictor();
    predictor.requested(1, base);
    const moved = movePoint(base, 2, [1, 1]);
    predictor.requested(2, moved);
    expect(predictor.predict(frameOf(base, 1, 4, 3), stateOf(moved))).toBeNull();
  });
});

describe('movedPoint(from, to)', () => {
  it('names the one moved point, −1 for equal points, and null for anything else', () => {
    expect(movedPoint(base, base)).toBe(-1);
    expect(movedPoint(base, { ...base, points: hexagon.map((p) => [p[0], p[1]] as const) })).toBe(-1);
    expect(movedPoint(base, movePoint(base, 4, [0, 0]))).toBe(4);
    expect(movedPoint(base, movePoint(movePoint(base, 4, [0, 0]), 5, [0, 0]))).toBeNull();
    expect(movedPoint(base, { ...base, ends: 'interpolate' })).toBeNull();
  });
});
