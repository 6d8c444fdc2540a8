/**
 * Bands for the indices 0 … count − 1 across a range, as d3-scale's scaleBand places them (centred, with inner
 * and outer padding as shares of a step), with what d3-axis asks of a band scale. The mask chart is in the first
 * download, and d3-scale would bring d3-interpolate and d3-color with it.
 */
export interface BandScale {
  (index: number): number | undefined;
  domain(): number[];
  range(): [number, number];
  bandwidth(): number;
  step(): number;
  round(): boolean;
  copy(): BandScale;
}

export function scaleBand(count: number, range: readonly [number, number], paddingInner: number, paddingOuter: number): BandScale {
  const [r0, r1] = range;
  const n = Math.max(0, Math.floor(count));
  const reverse = r1 < r0;
  const [low, high] = reverse ? [r1, r0] : [r0, r1];
  const step = (high - low) / Math.max(1, n - paddingInner + paddingOuter * 2);
  const start = low + (high - low - step * (n - paddingInner)) * 0.5;
  const at = (i: number): number => start + step * (reverse ? n - 1 - i : i);
  const scale = ((index: number) => (Number.isInteger(index) && index >= 0 && index < n ? at(index) : undefined)) as BandScale;
  scale.domain = () => Array.from({ length: n }, (_, i) => i);
  scale.range = () => [r0, r1];
  scale.bandwidth = () => step * (1 - paddingInner);
  scale.step = () => step;
  scale.round = () => false;
  scale.copy = () => scaleBand(count, range, paddingInner, paddingOuter);
  return scale;
}
