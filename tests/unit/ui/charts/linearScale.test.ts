import fc from 'fast-check';
import { scaleBand as d3Band, scaleLinear as d3Linear } from 'd3-scale';
import { describe, expect, it } from 'vitest';
import { scaleBand } from '../../../../src/ui/charts/bandScale';
import { scaleLinear } from '../../../../src/ui/charts/linearScale';

const finite = fc.double({ min: -1e6, max: 1e6, noNaN: true });
const close = (a: number, b: number) => expect(Math.abs(a - b)).toBeLessThanOrEqual(1e-9 * Math.max(1, Math.abs(a), Math.abs(b)));

describe('the charts’ own scales agree with d3-scale', () => {
  it('linear: values, invert, nice and ticks', () => {
    fc.assert(
      fc.property(finite, finite, finite, finite, finite, fc.integer({ min: 1, max: 20 }), (d0, d1, r0, r1, v, count) => {
        fc.pre(Math.abs(d1 - d0) > 1e-6 && Math.abs(r1 - r0) > 1e-6);
        const ours = scaleLinear().domain([d0, d1]).range([r0, r1]);
        const theirs = d3Linear().domain([d0, d1]).range([r0, r1]);
        close(ours(v), theirs(v));
        close(ours.invert(v), theirs.invert(v));
        expect(ours.ticks(count)).toEqual(theirs.ticks(count));
        expect(ours.copy().nice().domain()).toEqual(theirs.copy().nice().domain());
        expect(ours.domain()).toEqual([d0, d1]);
      }),
    );
  });

  it('band: positions and width, with inner and outer padding', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 600 }), finite, finite, (count, r0, r1) => {
        const ours = scaleBand(count, [r0, r1], 0.2, 0.1);
        const theirs = d3Band<number>().domain(Array.from({ length: count }, (_, i) => i)).range([r0, r1]).paddingInner(0.2).paddingOuter(0.1);
        close(ours.bandwidth(), theirs.bandwidth());
        for (const i of [0, Math.floor(count / 2), count - 1]) close(ours(i)!, theirs(i)!);
        expect(ours(count)).toBeUndefined();
        expect(ours(0.5)).toBeUndefined();
      }),
    );
  });
});
