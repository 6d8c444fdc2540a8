import { describe, expect, it } from 'vitest';
import { maskInfo } from '../../../../src/core/index';
import { makeMask } from '../../../../src/schemes/index';
import { curveFacts } from '../../../../src/state/nonvisual/curveFacts';
import type { CurveSamples } from '../../../../src/state/nonvisual/curveSamples';
import { curveTree, inflectionsText, markerText, maskTree, phiTree } from '../../../../src/ui/nonvisual/describe';

// Chaikin's scheme: the mask [1, 3, 3, 1] / 4, φ the quadratic B-spline on [0, 3], C¹.
const chaikin = maskInfo(makeMask({ family: 'pitolli', h: 1, N: 2, M: 2 }));

function circle(count: number): CurveSamples {
  const points = new Float64Array(2 * count);
  for (let i = 0; i < count; i++) [points[2 * i], points[2 * i + 1]] = [2 + Math.cos((2 * Math.PI * i) / count), Math.sin((2 * Math.PI * i) / count)];
  return { points, closed: true, density: count / 4, domain: [0, 4], count };
}

describe('the descriptions', () => {
  it('the mask: a summary, then every coefficient as its exact fraction', () => {
    const tree = maskTree([0.25, 0.75, 0.75, 0.25], 2, 2);
    expect(tree.label).toBe('Mask: 4 coefficients, dilation M = 2, sum 2');
    expect(tree.children.map((c) => c.label)).toEqual(['a0 = 1/4', 'a1 = 3/4', 'a2 = 3/4', 'a3 = 1/4']);
    expect(maskTree([-1 / 16, 9 / 16], 2, 0.5).children[0]!.label).toBe('a0 = −1/16');
  });

  it('φ: support, maximum, smoothness and sign', () => {
    // The quadratic B-spline's samples at the half integers: 0, 1/8, 1/2, 3/4, 1/2, 1/8, 0.
    const x = [0, 0.5, 1, 1.5, 2, 2.5, 3];
    const y = [0, 0.125, 0.5, 0.75, 0.5, 0.125, 0];
    const tree = phiTree(x, y, chaikin);
    expect(tree.label).toBe('Refinable function φ: support [0, 3], maximum 0.75, C¹, φ ≥ 0');
    expect(tree.children.map((c) => c.label)).toEqual([
      'Support: φ is zero outside [0, 3]',
      'Maximum 0.75 at x = 1.5',
      'Smoothness: C¹',
      'Sign: φ ≥ 0 at every sample',
    ]);
    const negative = phiTree(x, [0, -0.25, 0.5, 1, 0.5, -0.25, 0], chaikin);
    expect(negative.children[3]!.label).toBe('Sign: φ < 0 somewhere; its least value is −0.25 at x = 0.5');
  });

  it('the curve: a summary, its arcs, and their sample points', () => {
    const samples = circle(400);
    const tree = curveTree(samples, curveFacts(samples), chaikin);
    expect(tree.label).toBe('Limit curve: closed, convex, 0 inflections, bounding box x from 1 to 3, y from −1 to 1');
    expect(tree.children).toHaveLength(1);
    expect(tree.children[0]!.label).toMatch(/^Arc 1 of 1: t from 0 to 3\.99, turns left, from \(3, 0\) to \(3, −0\.0157\); largest curvature 1 at t = /);
    expect(tree.children[0]!.children).toHaveLength(9);
    expect(tree.children[0]!.children[0]!.label).toBe('t = 0: (3, 0), κ = 1');
  });

  it('a limit that is not a curve says so, and has no arcs', () => {
    const box = maskInfo(makeMask({ family: 'custom', M: 2, a: [1, 1] }));
    const samples = circle(8);
    expect(curveTree(samples, curveFacts(samples), box)).toEqual({ label: 'The limit is not a continuous curve: its 8 exact points are drawn unjoined.', children: [] });
    expect(curveTree(null, null, null).label).toBe('There is no curve drawn for this design.');
  });

  it('an inflection count the sampling has not settled is given with the count at half the samples', () => {
    const facts = curveFacts(circle(400));
    expect(inflectionsText({ ...facts, inflections: [1, 2, 3, 4], coarseInflections: 2 })).toBe(
      '4 inflections at the drawn resolution, 2 at half of it: the count is the sampling’s',
    );
    expect(inflectionsText({ ...facts, inflections: [1, 2], coarseInflections: 2 })).toBe('2 inflections');
  });

  it('the marker’s readout: t, γ(t) and κ(t)', () => {
    const samples = circle(400);
    expect(markerText(samples, curveFacts(samples), 100)).toBe('t = 1, γ(t) = (2, 1), κ(t) = 1');
  });
});
