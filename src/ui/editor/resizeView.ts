import type { ViewTransform } from './viewTransform';

export type Size = readonly [number, number];

/**
 * The view after the editor is resized from `before` to `after` pixels, for a view the user has panned or zoomed:
 * the data point at the centre stays at the centre, and the scale follows the smaller of the two ratios, so that
 * what was in view stays in view. (A view the user has not moved is simply fitted again.)
 */
export function resizedTransform(t: ViewTransform, before: Size, after: Size): ViewTransform {
  const [w0, h0] = before;
  const [w1, h1] = after;
  if (!(w0 > 0 && h0 > 0 && w1 > 0 && h1 > 0)) return t;
  const ratio = Math.min(w1 / w0, h1 / h0);
  // The data point under the old centre: u = (w0/2 − x) / k, v = (y − h0/2) / k.
  const u = (w0 / 2 - t.x) / t.k;
  const v = (t.y - h0 / 2) / t.k;
  const k = t.k * ratio;
  return { k, x: w1 / 2 - k * u, y: h1 / 2 + k * v };
}
