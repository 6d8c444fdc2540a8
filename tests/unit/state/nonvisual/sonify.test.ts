import { describe, expect, it } from 'vitest';
import { curveFacts } from '../../../../src/state/nonvisual/curveFacts';
import type { CurveSamples } from '../../../../src/state/nonvisual/curveSamples';
import { curveTrace, maskTrace, phiTrace } from '../../../../src/state/nonvisual/sonify';

/** An open arc rising from (0, 0) to (1, 1) along y = x², t from 2 to 5 at 10 samples per span. */
function risingArc(): CurveSamples {
  const count = 31;
  const points = new Float64Array(2 * count);
  for (let i = 0; i < count; i++) [points[2 * i], points[2 * i + 1]] = [i / 30, (i / 30) ** 2];
  return { points, closed: false, density: 10, domain: [2, 5], count };
}

describe('the curve trace', () => {
  const samples = risingArc();
  const trace = curveTrace(samples, curveFacts(samples), 3);

  it('rises in pitch along a rising arc, from 220 Hz at the lowest point to 880 Hz at the highest', () => {
    const frequencies = trace.glide.map((p) => p.frequency);
    for (let i = 1; i < frequencies.length; i++) expect(frequencies[i]!).toBeGreaterThan(frequencies[i - 1]!);
    expect(frequencies[0]).toBeCloseTo(220, 9);
    expect(frequencies[frequencies.length - 1]).toBeCloseTo(880, 9);
    // Halfway up in y is one octave up: 440 Hz at x = 1/√2 (not a sample), so between its neighbours.
    const half = trace.glide.findIndex((p) => p.frequency > 440);
    expect(trace.glide[half - 1]!.frequency).toBeLessThan(440);
  });

  it('pans from full left to full right as x goes from its least to its largest, over the given seconds', () => {
    expect(trace.glide[0]).toMatchObject({ at: 0, pan: -1 });
    expect(trace.glide[trace.glide.length - 1]!.pan).toBeCloseTo(1, 12);
    expect(trace.glide[trace.glide.length - 1]!.at).toBeCloseTo(3, 12);
    expect(trace.duration).toBe(3);
  });

  it('ticks where a span between control points starts: t = 3, 4 and 5', () => {
    const ticks = trace.notes.filter((n) => n.kind === 'tick').map((n) => n.at);
    expect(ticks).toHaveLength(3);
    [1, 2, 3].forEach((s, k) => expect(ticks[k]).toBeCloseTo(s, 9));
  });

  it('has a distinct note at each inflection and at each arc’s largest curvature', () => {
    // y = x² has no inflection, and its curvature 2/(1 + 4x²)^1.5 is largest at its vertex, x = 0.
    expect(trace.notes.filter((n) => n.kind === 'inflection')).toEqual([]);
    const peaks = trace.notes.filter((n) => n.kind === 'peak');
    expect(peaks).toHaveLength(1);
    expect(peaks[0]!.at).toBeLessThan(0.2);
    const kinds = new Set(trace.notes.map((n) => `${n.kind}:${n.frequency}`));
    expect(kinds.size).toBe(2);
  });
});

describe('the φ trace', () => {
  it('follows φ in pitch, from min(φ, 0) to its maximum, with noise where φ < 0', () => {
    const trace = phiTrace([0, 1, 2, 3, 4], [0, -0.5, 0, 1, 0], 4);
    expect(trace.glide.map((p) => p.at)).toEqual([0, 1, 2, 3, 4]);
    expect(trace.glide[1]!.frequency).toBeCloseTo(220, 9);
    expect(trace.glide[3]!.frequency).toBeCloseTo(880, 9);
    // φ = 0 is a third of the way from −0.5 to 1: two thirds of an octave... of two octaves, 220 · 2^(2/3).
    expect(trace.glide[0]!.frequency).toBeCloseTo(220 * 2 ** (2 / 3), 9);
    expect(trace.glide.map((p) => p.pan)).toEqual([-1, -0.5, 0, 0.5, 1]);
    expect(trace.noise).toEqual([{ at: 0, duration: 2 }]);
  });

  it('has no noise when φ ≥ 0', () => {
    expect(phiTrace([0, 1, 2], [0, 1, 0]).noise).toEqual([]);
  });
});

describe('the mask trace', () => {
  it('plays a_0 … a_K as tones in order, pitch by value and pan by k', () => {
    const trace = maskTrace([1 / 4, 3 / 4, 3 / 4, 1 / 4]);
    expect(trace.notes.map((n) => n.kind)).toEqual(['coefficient', 'coefficient', 'coefficient', 'coefficient']);
    trace.notes.forEach((n, k) => expect(n.at).toBeCloseTo(0.3 * k, 12));
    expect(trace.notes[1]!.frequency).toBeCloseTo(880, 9);
    expect(trace.notes[0]!.frequency).toBeCloseTo(220 * 2 ** (2 / 3), 9);
    [-1, -1 / 3, 1 / 3, 1].forEach((pan, k) => expect(trace.notes[k]!.pan).toBeCloseTo(pan, 12));
    expect(maskTrace([1, 1], 2).duration).toBeCloseTo(0.3, 12);
  });
});
