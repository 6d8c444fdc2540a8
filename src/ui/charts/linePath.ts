/** Coordinates are written to this many decimals, as d3-shape writes them. */
const K = 10 ** 3;
const round = (value: number): number => Math.round(value * K) / K;

/**
 * SVG path data of the straight line through (x(k), y(v_k)) for the values v_0, v_1, …: what d3-shape's
 * line() writes for them, null for none. The first frame's charts use this one: d3-shape's bundle keeps all
 * its curve factories, which no tree-shaking removes.
 */
export function linePath(values: ArrayLike<number>, x: (index: number) => number, y: (value: number) => number): string | null {
  if (values.length === 0) return null;
  let d = '';
  for (let k = 0; k < values.length; k++) d += `${k === 0 ? 'M' : 'L'}${round(x(k))},${round(y(values[k]!))}`;
  // A lone point is a closed subpath, as d3-shape draws it.
  return values.length === 1 ? `${d}Z` : d;
}
