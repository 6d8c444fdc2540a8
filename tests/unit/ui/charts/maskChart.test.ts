import { afterEach, describe, expect, it } from 'vitest';
import type { Design } from '../../../../src/state/types';
import { createMaskChart } from '../../../../src/ui/charts/maskChart';
import { frameOf } from '../frames';
import { mount, unmount } from '../mount';

const square = [[0, 0], [1, 0], [1, 1], [0, 1]] as const;
const design = (N: number, M: number): Design => ({ scheme: { family: 'bspline', N, M }, points: square, closed: true, ends: 'free', level: 'auto' });

const binomial = (n: number, k: number): number => (k === 0 ? 1 : (binomial(n, k - 1) * (n - k + 1)) / k);

function drawn(root: HTMLElement): { heights: number[]; titles: string[]; labels: string[] } {
  const bars = [...root.querySelectorAll<SVGGElement>('g.mask-coefficient')];
  return {
    heights: bars.map((g) => Number(g.querySelector('rect')!.getAttribute('height'))),
    titles: bars.map((g) => g.querySelector('title')!.textContent ?? ''),
    labels: bars.map((g) => g.querySelector('text')!.textContent ?? ''),
  };
}

afterEach(unmount);

describe('the mask chart', () => {
  it('draws the cubic B-spline’s mask as five bars in the ratio 1 : 4 : 6 : 4 : 1, labelled as fractions', () => {
    const d = design(3, 2);
    const { root, show } = mount(createMaskChart, d);
    show(frameOf(d));
    const { heights, titles, labels } = drawn(root);
    expect(heights).toHaveLength(5);
    for (let k = 0; k < 5; k++) expect(heights[k]! / heights[0]!).toBeCloseTo(binomial(4, k), 9);
    expect(titles).toEqual(['a0 = 0.125', 'a1 = 0.5', 'a2 = 0.75', 'a3 = 0.5', 'a4 = 0.125']);
    expect(labels).toEqual(['1/8', '1/2', '3/4', '1/2', '1/8']);
  });

  it('draws the ternary linear B-spline’s mask 1/3, 2/3, 1, 2/3, 1/3 and says what it shows', () => {
    const d = design(1, 3);
    const { root, show } = mount(createMaskChart, d);
    show(frameOf(d));
    const { heights, titles } = drawn(root);
    expect(heights.map((h) => h / heights[0]!)).toEqual([1, 2, 3, 2, 1].map((r) => expect.closeTo(r, 9)));
    expect(titles[2]).toBe('a2 = 1');
    expect(root.textContent).toContain('M = 3');
  });

  it('draws no bars and says so when there is no frame', () => {
    const { root } = mount(createMaskChart);
    expect(root.querySelectorAll('g.mask-coefficient')).toHaveLength(0);
    expect(root.textContent).toMatch(/No mask/);
  });
});
