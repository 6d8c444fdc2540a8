import { describe, expect, it } from 'vitest';
import { FRAME_DRAW_MS } from '../../../src/core/budgets';
import { drawsNow } from '../../../src/ui/frameBudget';

describe('drawsNow', () => {
  it('draws a view in the frame while its last drawing time still ends within the budget', () => {
    expect(drawsNow({ spent: 3, cost: 4, waited: false }, 8)).toBe(true);
    expect(drawsNow({ spent: 4, cost: 4, waited: false }, 8)).toBe(true);
    expect(drawsNow({ spent: 4.5, cost: 4, waited: false }, 8)).toBe(false);
    expect(drawsNow({ spent: 9, cost: 0, waited: false }, 8)).toBe(false);
  });

  it('never lets a view wait two frames, and draws one not timed yet', () => {
    expect(drawsNow({ spent: 100, cost: 50, waited: true }, 8)).toBe(true);
    expect(drawsNow({ spent: 100, cost: undefined, waited: false }, 8)).toBe(true);
  });

  it('defaults to FRAME_DRAW_MS, which leaves a 60 Hz frame room for its layout and paint', () => {
    expect(FRAME_DRAW_MS).toBeGreaterThanOrEqual(4);
    expect(FRAME_DRAW_MS).toBeLessThanOrEqual(1000 / 60 / 2);
    expect(drawsNow({ spent: FRAME_DRAW_MS - 1, cost: 1, waited: false })).toBe(true);
    expect(drawsNow({ spent: FRAME_DRAW_MS - 1, cost: 1.5, waited: false })).toBe(false);
  });
});
