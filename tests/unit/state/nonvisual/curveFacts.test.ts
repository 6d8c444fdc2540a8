import { describe, expect, it } from 'vitest';
import { curveFacts } from '../../../../src/state/nonvisual/curveFacts';
import { parameterAt, type CurveSamples } from '../../../../src/state/nonvisual/curveSamples';
import { markerStep } from '../../../../src/state/nonvisual/marker';

/** Samples of the function (x(s), y(s)) at count parameters s = domain[0] + i / density. */
function sampled(count: number, closed: boolean, density: number, domain: [number, number], at: (i: number) => [number, number]): CurveSamples {
  const points = new Float64Array(2 * count);
  for (let i = 0; i < count; i++) [points[2 * i], points[2 * i + 1]] = at(i);
  return { points, closed, density, domain, count };
}

const circle = (count: number) => sampled(count, true, count / 5, [0, 5], (i) => [Math.cos((2 * Math.PI * i) / count), Math.sin((2 * Math.PI * i) / count)]);
/** y = sin x on [0, 4π]: inflections at π, 2π and 3π, |κ| largest (1) at π/2 + kπ. */
const sine = (count: number) => sampled(count, false, 10, [0, (count - 1) / 10], (i) => {
  const x = (4 * Math.PI * i) / (count - 1);
  return [x, Math.sin(x)];
});
const xAt = (s: CurveSamples, i: number) => s.points[2 * (i % s.count)]!;

describe('curve facts', () => {
  it('a circle is closed, convex, has no inflection, one arc turning left and the box [−1, 1]²', () => {
    const facts = curveFacts(circle(400));
    expect(facts.convex).toBe(true);
    expect(facts.inflections).toEqual([]);
    expect(facts.arcs).toHaveLength(1);
    expect(facts.arcs[0]!.turn).toBe(1);
    expect(facts.box.minX).toBeCloseTo(-1, 9);
    expect(facts.box.maxX).toBeCloseTo(1, 9);
    expect(facts.box.minY).toBeCloseTo(-1, 4);
    expect(facts.box.maxY).toBeCloseTo(1, 4);
  });

  it('y = sin x has its inflections at π, 2π and 3π, and each arc its largest curvature at π/2 + kπ', () => {
    const s = sine(801);
    const facts = curveFacts(s);
    expect(facts.convex).toBe(false);
    expect(facts.inflections.map((i) => xAt(s, i))).toHaveLength(3);
    facts.inflections.forEach((i, k) => expect(Math.abs(xAt(s, i) - (k + 1) * Math.PI)).toBeLessThan(0.05));
    expect(facts.arcs.map((arc) => arc.turn)).toEqual([-1, 1, -1, 1]);
    facts.arcs.forEach((arc, k) => expect(Math.abs(xAt(s, arc.peak!) - (Math.PI / 2 + k * Math.PI))).toBeLessThan(0.05));
  });

  it('a closed curve that bends both ways counts the inflections round the seam too', () => {
    // r = 1 + 0.5 cos 3θ: a rounded trefoil, six inflections.
    const count = 600;
    const s = sampled(count, true, count / 6, [0, 6], (i) => {
      const a = (2 * Math.PI * i) / count;
      const r = 1 + 0.5 * Math.cos(3 * a);
      return [r * Math.cos(a), r * Math.sin(a)];
    });
    const facts = curveFacts(s);
    expect(facts.convex).toBe(false);
    expect(facts.inflections).toHaveLength(6);
    expect(facts.arcs).toHaveLength(6);
  });

  it('counts the inflections again on every other sample: a wiggle at the sampling step shows there as a different count', () => {
    expect(curveFacts(sine(801)).coarseInflections).toBe(3);
    // y = sin x + ε(−1)^i: κ changes sign at every sample, while every other sample sees sin x alone.
    const wiggly = sampled(801, false, 10, [0, 80], (i) => {
      const x = (4 * Math.PI * i) / 800;
      return [x, Math.sin(x) + 1e-3 * (i % 2 === 0 ? 1 : -1)];
    });
    const facts = curveFacts(wiggly);
    expect(facts.inflections.length).toBeGreaterThan(100);
    expect(facts.coarseInflections).toBe(3);
  });

  it('the parameter of sample i is domain[0] + i / density', () => {
    expect(parameterAt(sine(801), 25)).toBe(2.5);
  });
});

describe('the curve marker', () => {
  const open = sine(81); // density 10: a step is round(10 / 8) = 1 sample, a span 10.
  const press = (key: string, shiftKey = false) => ({ key, shiftKey });
  it('starts at an end, moves a step or (Shift) a span, and stops at the ends of an open curve', () => {
    expect(markerStep(open, null, press('ArrowRight'))).toBe(0);
    expect(markerStep(open, null, press('ArrowLeft'))).toBe(80);
    expect(markerStep(open, 5, press('ArrowRight'))).toBe(6);
    expect(markerStep(open, 5, press('ArrowRight', true))).toBe(15);
    expect(markerStep(open, 75, press('ArrowRight', true))).toBe(80);
    expect(markerStep(open, 3, press('ArrowLeft', true))).toBe(0);
    expect(markerStep(open, 40, press('Home'))).toBe(0);
    expect(markerStep(open, 40, press('End'))).toBe(80);
    expect(markerStep(open, 40, press('a'))).toBeNull();
  });

  it('wraps round a closed curve', () => {
    const round = circle(400); // density 80: a step is 10 samples.
    expect(markerStep(round, 395, press('ArrowRight'))).toBe(5);
    expect(markerStep(round, 5, press('ArrowLeft'))).toBe(395);
  });
});
