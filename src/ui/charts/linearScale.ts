import { tickIncrement, ticks } from 'd3-array';

/**
 * A linear scale from numbers to pixels, with what d3-axis asks of one (ticks, copy, domain, range) and nice() and
 * invert(): d3-scale's scaleLinear interpolates any value (colours, dates, strings), and d3-interpolate and
 * d3-color then weigh a tenth of the first download, for charts that only map numbers.
 */
export interface LinearScale {
  (value: number): number;
  domain(): [number, number];
  domain(domain: readonly [number, number]): LinearScale;
  range(): [number, number];
  range(range: readonly [number, number]): LinearScale;
  /** Extends the domain to round tick values, as d3's nice(10). */
  nice(count?: number): LinearScale;
  invert(pixel: number): number;
  ticks(count?: number): number[];
  copy(): LinearScale;
}

export function scaleLinear(): LinearScale {
  return linear([0, 1], [0, 1]);
}

function linear(d: [number, number], r: [number, number]): LinearScale {
  let [d0, d1] = d;
  let [r0, r1] = r;
  const scale = ((value: number) => (d1 === d0 ? (r0 + r1) / 2 : r0 + ((value - d0) / (d1 - d0)) * (r1 - r0))) as LinearScale;
  scale.domain = ((next?: readonly [number, number]) => {
    if (next === undefined) return [d0, d1];
    [d0, d1] = next;
    return scale;
  }) as LinearScale['domain'];
  scale.range = ((next?: readonly [number, number]) => {
    if (next === undefined) return [r0, r1];
    [r0, r1] = next;
    return scale;
  }) as LinearScale['range'];
  // d3-scale's own rounding: at most ten rounds of tickIncrement, until the step stays the same.
  scale.nice = (count = 10) => {
    const reverse = d1 < d0;
    let [start, stop] = reverse ? [d1, d0] : [d0, d1];
    let previous: number | undefined;
    for (let round = 0; round < 10; round++) {
      const step = tickIncrement(start, stop, count);
      if (step === previous) {
        [d0, d1] = reverse ? [stop, start] : [start, stop];
        break;
      }
      if (step > 0) [start, stop] = [Math.floor(start / step) * step, Math.ceil(stop / step) * step];
      else if (step < 0) [start, stop] = [Math.ceil(start * step) / step, Math.floor(stop * step) / step];
      else break;
      previous = step;
    }
    return scale;
  };
  scale.invert = (pixel) => (r1 === r0 ? (d0 + d1) / 2 : d0 + ((pixel - r0) / (r1 - r0)) * (d1 - d0));
  scale.ticks = (count = 10) => ticks(d0, d1, count);
  scale.copy = () => linear([d0, d1], [r0, r1]);
  return scale;
}
