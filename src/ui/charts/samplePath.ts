/**
 * SVG path data of the samples (sx(x_i), sy(y_i)) as unjoined dots: zero-length segments that a round line cap
 * draws as dots, for a discontinuous series, where a line would invent the values across its jumps. Samples that
 * land in the same viewBox unit are drawn once, so the path stays short whatever the number of samples.
 */
export function dotsPath(
  x: ArrayLike<number>,
  y: ArrayLike<number>,
  sx: (value: number) => number,
  sy: (value: number) => number,
): string {
  const count = Math.min(x.length, y.length);
  const seen = new Set<string>();
  let d = '';
  for (let i = 0; i < count; i++) {
    if (!Number.isFinite(y[i]!)) continue;
    const px = sx(x[i]!);
    const py = sy(y[i]!);
    const cell = `${Math.round(px)},${Math.round(py)}`;
    if (seen.has(cell)) continue;
    seen.add(cell);
    d += `M${px.toFixed(2)},${py.toFixed(2)}h0`;
  }
  return d;
}
