import { describe, expect, it } from 'vitest';
import { distinctOverlays, liveOverlay } from '../../../../src/state/teach/shownOverlays';
import type { OverlaySpec } from '../../../../src/state/teach/lessons';

const spec = (h: number, extra: Partial<OverlaySpec> = {}): OverlaySpec => ({ scheme: { family: 'pitolli', h, N: 2, M: 3 }, style: 'solid', weight: 'normal', label: `h = ${h}`, ...extra });

describe('a reference series that is the live scheme', () => {
  it('is left out of the drawn references and names the live curve instead; a pin of it stays', () => {
    const series = [spec(0.75), spec(0.5, { style: 'dashed' }), spec(0.75, { pin: 1, label: 'Pin 1' })];
    const live = { family: 'pitolli', h: 0.75, N: 2, M: 3 } as const;
    expect(distinctOverlays(series, live).map((s) => s.label)).toEqual(['h = 0.5', 'Pin 1']);
    expect(liveOverlay(series, live)?.label).toBe('h = 0.75');
    expect(liveOverlay(series, { ...live, M: 2 })).toBeNull();
    expect(distinctOverlays(series, { ...live, M: 2 })).toHaveLength(3);
  });
});
