import { afterEach, describe, expect, it, vi } from 'vitest';
import { MAX_EXPORT_FIT_MS } from '../../../../src/core/budgets';
import { initialState } from '../../../../src/state/defaults';
import type { CurveConverter } from '../../../../src/ui/exportCurve/convertClient';
import type { ConvertResponse } from '../../../../src/ui/exportCurve/convertProtocol';
import { withCubics } from '../../../../src/ui/toolbar/drawingCubics';
import type { CurveDrawing } from '../../../../src/ui/toolbar/svgDocument';

const state = initialState();
const drawing: CurveDrawing = { points: state.design.points, closed: true, curve: Float64Array.of(0, 0, 1, 0, 1, 1), title: 't' };
const segments = Float64Array.of(0, 0, 0.3, 0, 0.7, 0, 1, 0);

function converter(answer: (resolve: (response: ConvertResponse | null) => void) => void): CurveConverter & { asked: number[] } {
  const asked: number[] = [];
  return {
    asked,
    convert(request) {
      asked.push(request.options.tolerance);
      return new Promise(answer);
    },
  };
}

afterEach(() => vi.useRealTimers());

describe('withCubics', () => {
  it('asks for 0.1 px at 800 px of the drawing, in design units, and takes the cubics', async () => {
    const fits = converter((resolve) => resolve({ id: 1, ok: true, conversion: { path: { segments, exact: false, maxError: 0 } } as never, polyline: null }));
    const result = await withCubics(drawing, state, fits);
    expect(result.bezier).toBe(segments);
    // Π_c's box with its 5 % margin is 1.1 wide.
    expect(fits.asked[0]).toBeCloseTo((0.1 * 1.1) / 800, 12);
  });

  it('keeps the points when the conversion fails, or when it takes longer than the budget', async () => {
    const failing = converter((resolve) => resolve({ id: 1, ok: false, error: 'no' }));
    expect((await withCubics(drawing, state, failing)).bezier).toBeUndefined();
    vi.useFakeTimers();
    const never = converter(() => {});
    const pending = withCubics(drawing, state, never);
    await vi.advanceTimersByTimeAsync(MAX_EXPORT_FIT_MS + 1);
    expect((await pending).bezier).toBeUndefined();
  });

  it('leaves a curve drawn as dots, or none, as it is, without asking', async () => {
    const fits = converter(() => {});
    expect(await withCubics({ ...drawing, unjoined: true }, state, fits)).toEqual({ ...drawing, unjoined: true });
    expect(await withCubics({ ...drawing, curve: null }, state, fits)).toEqual({ ...drawing, curve: null });
    expect(fits.asked).toEqual([]);
  });
});
