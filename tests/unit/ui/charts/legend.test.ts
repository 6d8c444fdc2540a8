import { describe, expect, it } from 'vitest';
import { labelLines, legendLayout } from '../../../../src/ui/charts/legend';

const entry = (label: string) => ({ label, className: 'series' });

describe('chart legends', () => {
  it('break a label too long for a row after its commas, every line within the room', () => {
    const label = 'S f and samples, Pitolli h = 0.5, N = 2, M = 3';
    const lines = labelLines(label, 30);
    expect(lines.join(' ')).toBe(label);
    expect(lines.length).toBeGreaterThan(1);
    for (const line of lines) expect(line.length).toBeLessThanOrEqual(30);
    expect(labelLines('f', 30)).toEqual(['f']);
  });

  it('give a wrapped entry rows of its own, and lay out larger text in fewer columns', () => {
    const entries = [entry('f'), entry('S f and samples, Pitolli h = 0.5, N = 2, M = 2'), entry('shape lost here')];
    const plain = legendLayout(entries, 356, 1);
    expect(plain.map((p) => p.row)).toEqual([0, 1, 2]);
    const large = legendLayout(entries, 356, 1.5);
    expect(large[1]!.lines.length).toBeGreaterThan(1);
    expect(large[2]!.row).toBe(large[1]!.row + large[1]!.lines.length);
    // Each line fits: its characters at 7 units each, scaled, after the 26-unit sample.
    for (const place of large) for (const line of place.lines) expect(place.x + 26 + line.length * 7 * 1.5).toBeLessThanOrEqual(356 + 7 * 1.5);
  });
});
