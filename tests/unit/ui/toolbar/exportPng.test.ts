import { describe, expect, it } from 'vitest';
import { exportScale } from '../../../../src/ui/toolbar/exportPng';

describe('exportScale', () => {
  it('draws Export PNG at twice the CSS size or more, whatever the screen, and at most 3×', () => {
    expect(exportScale(1)).toBe(2);
    expect(exportScale(0.5)).toBe(2);
    expect(exportScale(2.5)).toBe(2.5);
    expect(exportScale(4)).toBe(3);
    expect(exportScale(Number.NaN)).toBe(2);
  });
});
